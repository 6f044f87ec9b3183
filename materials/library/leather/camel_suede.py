# matfarm: dialect=named blender=5.0
# family: leather
# name: Camel Suede
# tags: leather, suede, camel, tan, brushed, nap, matte, velvety, shoes
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    nap = nodes.new('ShaderNodeTexNoise')
    brush_stretch = nodes.new('ShaderNodeMapping')
    brush = nodes.new('ShaderNodeTexNoise')
    nap_ramp = nodes.new('ShaderNodeValToRGB')
    fuzz_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    fuzz_mix.data_type = 'RGBA'
    fuzz_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], nap.inputs['Vector'])
    links.new(coords.outputs['Object'], brush_stretch.inputs['Vector'])
    links.new(brush_stretch.outputs['Vector'], brush.inputs['Vector'])
    links.new(brush.outputs['Fac'], nap_ramp.inputs['Fac'])
    links.new(nap_ramp.outputs['Color'], fuzz_mix.inputs['A'])
    links.new(nap.outputs['Color'], fuzz_mix.inputs['B'])
    links.new(nap.outputs['Fac'], bump.inputs['Height'])
    links.new(fuzz_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    nap.inputs['Scale'].default_value = 70.0
    nap.inputs['Detail'].default_value = 10.0
    nap.inputs['Roughness'].default_value = 0.75
    brush_stretch.inputs['Scale'].default_value = [1.0, 3.5, 1.0]
    brush.inputs['Scale'].default_value = 2.0
    brush.inputs['Detail'].default_value = 3.0
    brush.inputs['Roughness'].default_value = 0.5
    nap_ramp.color_ramp.elements[0].position = 0.3
    nap_ramp.color_ramp.elements[0].color = [0.209, 0.091, 0.034, 1.0]
    nap_ramp.color_ramp.elements[1].position = 0.7
    nap_ramp.color_ramp.elements[1].color = [0.352, 0.165, 0.068, 1.0]
    fuzz_mix.inputs['Factor'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 1.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.2
    bsdf.inputs['Sheen Weight'].default_value = 1.0
    bsdf.inputs['Sheen Roughness'].default_value = 0.45

# matfarm: dialect=named blender=5.0
# family: leather
# name: Forest Green Suede
# tags: leather, suede, green, forest green, nap, matte, soft, rubbed
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    rubs = nodes.new('ShaderNodeTexVoronoi')
    strokes_map = nodes.new('ShaderNodeMapping')
    strokes = nodes.new('ShaderNodeTexNoise')
    mark = nodes.new('ShaderNodeMath')
    nap_ramp = nodes.new('ShaderNodeValToRGB')
    fuzz = nodes.new('ShaderNodeTexNoise')
    fuzz_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    rubs.feature = 'SMOOTH_F1'
    mark.operation = 'MULTIPLY_ADD'
    fuzz_mix.data_type = 'RGBA'
    fuzz_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], rubs.inputs['Vector'])
    links.new(coords.outputs['Object'], strokes_map.inputs['Vector'])
    links.new(strokes_map.outputs['Vector'], strokes.inputs['Vector'])
    links.new(rubs.outputs['Distance'], mark.inputs['Value'])
    links.new(strokes.outputs['Fac'], mark.inputs['Value_002'])
    links.new(mark.outputs['Value'], nap_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], fuzz.inputs['Vector'])
    links.new(nap_ramp.outputs['Color'], fuzz_mix.inputs['A'])
    links.new(fuzz.outputs['Color'], fuzz_mix.inputs['B'])
    links.new(fuzz.outputs['Fac'], bump.inputs['Height'])
    links.new(fuzz_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    rubs.inputs['Scale'].default_value = 4.0
    rubs.inputs['Randomness'].default_value = 1.0
    rubs.inputs['Smoothness'].default_value = 0.8
    strokes_map.inputs['Rotation'].default_value = [0.0, 0.0, 0.4]
    strokes_map.inputs['Scale'].default_value = [2.0, 1.0, 1.0]
    strokes.inputs['Scale'].default_value = 3.0
    strokes.inputs['Detail'].default_value = 3.0
    strokes.inputs['Roughness'].default_value = 0.5
    mark.inputs['Value_001'].default_value = 0.3
    nap_ramp.color_ramp.elements[0].position = 0.3
    nap_ramp.color_ramp.elements[0].color = [0.015, 0.036, 0.012, 1.0]
    nap_ramp.color_ramp.elements[1].position = 0.9
    nap_ramp.color_ramp.elements[1].color = [0.026, 0.061, 0.02, 1.0]
    fuzz.inputs['Scale'].default_value = 90.0
    fuzz.inputs['Detail'].default_value = 8.0
    fuzz.inputs['Roughness'].default_value = 0.7
    fuzz_mix.inputs['Factor'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.12
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 1.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.15
    bsdf.inputs['Sheen Weight'].default_value = 0.8
    bsdf.inputs['Sheen Roughness'].default_value = 0.5

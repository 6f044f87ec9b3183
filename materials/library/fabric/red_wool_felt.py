# matfarm: dialect=named blender=5.0
# family: fabric
# name: Red Wool Felt
# tags: fabric, felt, wool, red, matte, nonwoven, craft, fibrous
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    fibres = nodes.new('ShaderNodeTexNoise')
    mottle = nodes.new('ShaderNodeTexNoise')
    felt_ramp = nodes.new('ShaderNodeValToRGB')
    fibre_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    fibre_mix.data_type = 'RGBA'
    fibre_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], fibres.inputs['Vector'])
    links.new(coords.outputs['Object'], mottle.inputs['Vector'])
    links.new(mottle.outputs['Fac'], felt_ramp.inputs['Fac'])
    links.new(felt_ramp.outputs['Color'], fibre_mix.inputs['A'])
    links.new(fibres.outputs['Color'], fibre_mix.inputs['B'])
    links.new(fibres.outputs['Fac'], bump.inputs['Height'])
    links.new(fibre_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    fibres.inputs['Scale'].default_value = 110.0
    fibres.inputs['Detail'].default_value = 12.0
    fibres.inputs['Roughness'].default_value = 0.75
    fibres.inputs['Distortion'].default_value = 0.6
    mottle.inputs['Scale'].default_value = 5.0
    mottle.inputs['Detail'].default_value = 4.0
    mottle.inputs['Roughness'].default_value = 0.5
    felt_ramp.color_ramp.elements[0].position = 0.3
    felt_ramp.color_ramp.elements[0].color = [0.238, 0.01, 0.012, 1.0]
    felt_ramp.color_ramp.elements[1].position = 0.7
    felt_ramp.color_ramp.elements[1].color = [0.381, 0.017, 0.02, 1.0]
    fibre_mix.inputs['Factor'].default_value = 0.25
    bump.inputs['Strength'].default_value = 0.45
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 1.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.2
    bsdf.inputs['Sheen Weight'].default_value = 0.7
    bsdf.inputs['Sheen Roughness'].default_value = 0.5

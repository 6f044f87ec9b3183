# matfarm: dialect=named blender=5.0
# family: fabric
# name: Brown Corduroy
# tags: fabric, corduroy, wale, ribbed, brown, cotton, velvety, trousers
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    wale_map = nodes.new('ShaderNodeMapping')
    wales = nodes.new('ShaderNodeTexWave')
    cord = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    dye_ramp = nodes.new('ShaderNodeValToRGB')
    shade_ramp = nodes.new('ShaderNodeValToRGB')
    shade_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    wales.wave_type = 'BANDS'
    wales.wave_profile = 'SIN'
    wales.bands_direction = 'X'
    cord.operation = 'POWER'
    shade_mix.data_type = 'RGBA'
    shade_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], wale_map.inputs['Vector'])
    links.new(wale_map.outputs['Vector'], wales.inputs['Vector'])
    links.new(wales.outputs['Fac'], cord.inputs['Value'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], dye_ramp.inputs['Fac'])
    links.new(cord.outputs['Value'], shade_ramp.inputs['Fac'])
    links.new(dye_ramp.outputs['Color'], shade_mix.inputs['A'])
    links.new(shade_ramp.outputs['Color'], shade_mix.inputs['B'])
    links.new(cord.outputs['Value'], bump.inputs['Height'])
    links.new(shade_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    wale_map.inputs['Scale'].default_value = [1.0, 0.02, 1.0]
    wales.inputs['Scale'].default_value = 15.7
    wales.inputs['Distortion'].default_value = 0.3
    wales.inputs['Detail'].default_value = 2.0
    wales.inputs['Detail Scale'].default_value = 1.0
    wales.inputs['Detail Roughness'].default_value = 0.5
    cord.inputs['Value_001'].default_value = 0.6
    tone.inputs['Scale'].default_value = 4.0
    tone.inputs['Detail'].default_value = 4.0
    tone.inputs['Roughness'].default_value = 0.5
    dye_ramp.color_ramp.elements[0].position = 0.3
    dye_ramp.color_ramp.elements[0].color = [0.048, 0.018, 0.006, 1.0]
    dye_ramp.color_ramp.elements[1].position = 0.7
    dye_ramp.color_ramp.elements[1].color = [0.084, 0.032, 0.011, 1.0]
    shade_ramp.color_ramp.elements[0].position = 0.0
    shade_ramp.color_ramp.elements[0].color = [0.014, 0.014, 0.014, 1.0]
    shade_ramp.color_ramp.elements[1].position = 0.7
    shade_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    shade_mix.inputs['Factor'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.9
    bump.inputs['Distance'].default_value = 0.004
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.2
    bsdf.inputs['Sheen Weight'].default_value = 0.5
    bsdf.inputs['Sheen Roughness'].default_value = 0.4

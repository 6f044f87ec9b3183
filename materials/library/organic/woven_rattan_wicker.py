# matfarm: dialect=named blender=5.0
# family: organic
# name: Woven Rattan Wicker
# tags: organic, wicker, rattan, woven, basket weave, honey, cane, furniture
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    over_under = nodes.new('ShaderNodeTexChecker')
    strands_x = nodes.new('ShaderNodeTexWave')
    strands_y = nodes.new('ShaderNodeTexWave')
    weave = nodes.new('ShaderNodeMix')
    round = nodes.new('ShaderNodeMath')
    fibre = nodes.new('ShaderNodeTexNoise')
    cane_ramp = nodes.new('ShaderNodeValToRGB')
    shade_ramp = nodes.new('ShaderNodeValToRGB')
    shade_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    strands_x.wave_type = 'BANDS'
    strands_x.wave_profile = 'SIN'
    strands_x.bands_direction = 'X'
    strands_y.wave_type = 'BANDS'
    strands_y.wave_profile = 'SIN'
    strands_y.bands_direction = 'Y'
    weave.data_type = 'FLOAT'
    round.operation = 'POWER'
    shade_mix.data_type = 'RGBA'
    shade_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], over_under.inputs['Vector'])
    links.new(coords.outputs['Object'], strands_x.inputs['Vector'])
    links.new(coords.outputs['Object'], strands_y.inputs['Vector'])
    links.new(over_under.outputs['Fac'], weave.inputs['Factor'])
    links.new(strands_x.outputs['Fac'], weave.inputs['A'])
    links.new(strands_y.outputs['Fac'], weave.inputs['B'])
    links.new(weave.outputs['Result'], round.inputs['Value'])
    links.new(coords.outputs['Object'], fibre.inputs['Vector'])
    links.new(fibre.outputs['Fac'], cane_ramp.inputs['Fac'])
    links.new(round.outputs['Value'], shade_ramp.inputs['Fac'])
    links.new(cane_ramp.outputs['Color'], shade_mix.inputs['A'])
    links.new(shade_ramp.outputs['Color'], shade_mix.inputs['B'])
    links.new(round.outputs['Value'], bump.inputs['Height'])
    links.new(shade_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    over_under.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    over_under.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    over_under.inputs['Scale'].default_value = 16.0
    strands_x.inputs['Scale'].default_value = 15.1
    strands_x.inputs['Distortion'].default_value = 0.0
    strands_x.inputs['Detail'].default_value = 0.0
    strands_x.inputs['Detail Scale'].default_value = 1.0
    strands_x.inputs['Detail Roughness'].default_value = 0.5
    strands_y.inputs['Scale'].default_value = 15.1
    strands_y.inputs['Distortion'].default_value = 0.0
    strands_y.inputs['Detail'].default_value = 0.0
    strands_y.inputs['Detail Scale'].default_value = 1.0
    strands_y.inputs['Detail Roughness'].default_value = 0.5
    round.inputs['Value_001'].default_value = 0.5
    fibre.inputs['Scale'].default_value = 120.0
    fibre.inputs['Detail'].default_value = 3.0
    fibre.inputs['Roughness'].default_value = 0.5
    cane_ramp.color_ramp.elements[0].position = 0.3
    cane_ramp.color_ramp.elements[0].color = [0.332, 0.144, 0.034, 1.0]
    cane_ramp.color_ramp.elements[1].position = 0.7
    cane_ramp.color_ramp.elements[1].color = [0.527, 0.254, 0.068, 1.0]
    shade_ramp.color_ramp.elements[0].position = 0.1
    shade_ramp.color_ramp.elements[0].color = [0.013, 0.007, 0.003, 1.0]
    shade_ramp.color_ramp.elements[1].position = 0.6
    shade_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    shade_mix.inputs['Factor'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.01
    bsdf.inputs['Roughness'].default_value = 0.4
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.2
    bsdf.inputs['Coat Roughness'].default_value = 0.3

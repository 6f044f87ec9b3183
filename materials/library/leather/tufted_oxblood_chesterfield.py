# matfarm: dialect=named blender=5.0
# family: leather
# name: Oxblood Chesterfield Tufting
# tags: leather, oxblood, red, burgundy, tufted, chesterfield, buttoned, diamond, glossy
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    diamond_grid = nodes.new('ShaderNodeMapping')
    rows_x = nodes.new('ShaderNodeTexWave')
    rows_y = nodes.new('ShaderNodeTexWave')
    body = nodes.new('ShaderNodeMath')
    puff = nodes.new('ShaderNodeMath')
    low_x = nodes.new('ShaderNodeMath')
    low_y = nodes.new('ShaderNodeMath')
    both_low = nodes.new('ShaderNodeMath')
    button = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    shade_ramp = nodes.new('ShaderNodeValToRGB')
    shade_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    rows_x.wave_type = 'BANDS'
    rows_x.wave_profile = 'SIN'
    rows_x.bands_direction = 'X'
    rows_y.wave_type = 'BANDS'
    rows_y.wave_profile = 'SIN'
    rows_y.bands_direction = 'Y'
    body.operation = 'MULTIPLY'
    puff.operation = 'POWER'
    low_x.operation = 'SUBTRACT'
    low_y.operation = 'SUBTRACT'
    both_low.operation = 'MULTIPLY'
    height.operation = 'MAXIMUM'
    shade_mix.data_type = 'RGBA'
    shade_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], diamond_grid.inputs['Vector'])
    links.new(diamond_grid.outputs['Vector'], rows_x.inputs['Vector'])
    links.new(diamond_grid.outputs['Vector'], rows_y.inputs['Vector'])
    links.new(rows_x.outputs['Fac'], body.inputs['Value'])
    links.new(rows_y.outputs['Fac'], body.inputs['Value_001'])
    links.new(body.outputs['Value'], puff.inputs['Value'])
    links.new(rows_x.outputs['Fac'], low_x.inputs['Value_001'])
    links.new(rows_y.outputs['Fac'], low_y.inputs['Value_001'])
    links.new(low_x.outputs['Value'], both_low.inputs['Value'])
    links.new(low_y.outputs['Value'], both_low.inputs['Value_001'])
    links.new(both_low.outputs['Value'], button.inputs['Value'])
    links.new(puff.outputs['Value'], height.inputs['Value'])
    links.new(button.outputs['Result'], height.inputs['Value_001'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(height.outputs['Value'], shade_ramp.inputs['Fac'])
    links.new(hide_ramp.outputs['Color'], shade_mix.inputs['A'])
    links.new(shade_ramp.outputs['Color'], shade_mix.inputs['B'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(shade_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    diamond_grid.inputs['Rotation'].default_value = [0.0, 0.0, 0.7854]
    diamond_grid.inputs['Scale'].default_value = [5.0, 5.0, 5.0]
    rows_x.inputs['Scale'].default_value = 0.3142
    rows_x.inputs['Distortion'].default_value = 0.0
    rows_x.inputs['Detail'].default_value = 0.0
    rows_x.inputs['Detail Scale'].default_value = 1.0
    rows_x.inputs['Detail Roughness'].default_value = 0.5
    rows_y.inputs['Scale'].default_value = 0.3142
    rows_y.inputs['Distortion'].default_value = 0.0
    rows_y.inputs['Detail'].default_value = 0.0
    rows_y.inputs['Detail Scale'].default_value = 1.0
    rows_y.inputs['Detail Roughness'].default_value = 0.5
    puff.inputs['Value_001'].default_value = 0.35
    low_x.inputs['Value'].default_value = 1.0
    low_y.inputs['Value'].default_value = 1.0
    button.inputs['From Min'].default_value = 0.93
    button.inputs['From Max'].default_value = 0.96
    button.inputs['To Min'].default_value = 0.0
    button.inputs['To Max'].default_value = 0.7
    tone.inputs['Scale'].default_value = 5.0
    tone.inputs['Detail'].default_value = 5.0
    tone.inputs['Roughness'].default_value = 0.5
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.048, 0.003, 0.004, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.7
    hide_ramp.color_ramp.elements[1].color = [0.107, 0.007, 0.009, 1.0]
    shade_ramp.color_ramp.elements[0].position = 0.0
    shade_ramp.color_ramp.elements[0].color = [0.068, 0.068, 0.068, 1.0]
    shade_ramp.color_ramp.elements[1].position = 0.6
    shade_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    shade_mix.inputs['Factor'].default_value = 1.0
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.02
    bsdf.inputs['Roughness'].default_value = 0.32
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.35
    bsdf.inputs['Coat Roughness'].default_value = 0.2

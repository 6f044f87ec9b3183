# matfarm: dialect=named blender=5.0
# family: wood
# name: Weathered Grey Decking
# tags: wood, weathered, grey, decking, silver, boards, outdoor, rough
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    planks = nodes.new('ShaderNodeTexBrick')
    scatter = nodes.new('ShaderNodeVectorMath')
    grain_stretch = nodes.new('ShaderNodeMapping')
    figure = nodes.new('ShaderNodeTexWave')
    groove = nodes.new('ShaderNodeMapRange')
    grime = nodes.new('ShaderNodeTexNoise')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    groove_dark = nodes.new('ShaderNodeMath')
    groove_mix = nodes.new('ShaderNodeMix')
    board_tint = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    gap_mix = nodes.new('ShaderNodeMix')
    face = nodes.new('ShaderNodeMath')
    groove_depth = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    planks.offset = 0.45
    planks.offset_frequency = 2
    scatter.operation = 'MULTIPLY_ADD'
    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SAW'
    figure.bands_direction = 'Y'
    groove_dark.operation = 'MULTIPLY'
    groove_mix.data_type = 'RGBA'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    gap_mix.data_type = 'RGBA'
    face.operation = 'SUBTRACT'
    groove_depth.operation = 'MULTIPLY'
    relief.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], planks.inputs['Vector'])
    links.new(planks.outputs['Color'], scatter.inputs['Vector'])
    links.new(coords.outputs['Object'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], grain_stretch.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(figure.outputs['Fac'], groove.inputs['Value'])
    links.new(coords.outputs['Object'], grime.inputs['Vector'])
    links.new(grime.outputs['Fac'], wood_ramp.inputs['Fac'])
    links.new(groove.outputs['Result'], groove_dark.inputs['Value'])
    links.new(groove_dark.outputs['Value'], groove_mix.inputs['Factor'])
    links.new(wood_ramp.outputs['Color'], groove_mix.inputs['A'])
    links.new(planks.outputs['Color'], board_tint.inputs['Fac'])
    links.new(groove_mix.outputs['Result'], tint_mix.inputs['A'])
    links.new(board_tint.outputs['Color'], tint_mix.inputs['B'])
    links.new(planks.outputs['Fac'], gap_mix.inputs['Factor'])
    links.new(tint_mix.outputs['Result'], gap_mix.inputs['A'])
    links.new(planks.outputs['Fac'], face.inputs['Value_001'])
    links.new(groove.outputs['Result'], groove_depth.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value'])
    links.new(groove_depth.outputs['Value'], relief.inputs['Value_001'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(gap_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    planks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    planks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    planks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    planks.inputs['Scale'].default_value = 1.0
    planks.inputs['Mortar Size'].default_value = 0.008
    planks.inputs['Mortar Smooth'].default_value = 0.0
    planks.inputs['Bias'].default_value = 0.0
    planks.inputs['Brick Width'].default_value = 2.2
    planks.inputs['Row Height'].default_value = 0.14
    scatter.inputs['Vector_001'].default_value = [3.7, 9.1, 0.0]
    grain_stretch.inputs['Scale'].default_value = [0.08, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 8.0
    figure.inputs['Distortion'].default_value = 14.0
    figure.inputs['Detail'].default_value = 5.0
    figure.inputs['Detail Scale'].default_value = 1.3
    figure.inputs['Detail Roughness'].default_value = 0.65
    groove.inputs['From Min'].default_value = 0.8
    groove.inputs['From Max'].default_value = 1.0
    groove.inputs['To Min'].default_value = 0.0
    groove.inputs['To Max'].default_value = 1.0
    grime.inputs['Scale'].default_value = 3.0
    grime.inputs['Detail'].default_value = 5.0
    grime.inputs['Roughness'].default_value = 0.5
    wood_ramp.color_ramp.elements[0].position = 0.3
    wood_ramp.color_ramp.elements[0].color = [0.171, 0.15, 0.122, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.7
    wood_ramp.color_ramp.elements[1].color = [0.301, 0.275, 0.238, 1.0]
    groove_dark.inputs['Value_001'].default_value = 0.7
    groove_mix.inputs['B'].default_value = [0.068, 0.056, 0.042, 1.0]
    board_tint.color_ramp.elements[0].position = 0.0
    board_tint.color_ramp.elements[0].color = [0.584, 0.533, 0.456, 1.0]
    board_tint.color_ramp.elements[1].position = 1.0
    board_tint.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    gap_mix.inputs['B'].default_value = [0.01, 0.009, 0.007, 1.0]
    face.inputs['Value'].default_value = 1.0
    groove_depth.inputs['Value_001'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.7
    bump.inputs['Distance'].default_value = 0.004
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.3

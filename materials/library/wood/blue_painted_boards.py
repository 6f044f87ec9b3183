# matfarm: dialect=named blender=5.0
# family: wood
# name: Blue Painted Boards
# tags: wood, painted, blue, boards, planks, rustic, worn, door, matte
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    board_turn = nodes.new('ShaderNodeMapping')
    planks = nodes.new('ShaderNodeTexBrick')
    scatter = nodes.new('ShaderNodeVectorMath')
    grain_stretch = nodes.new('ShaderNodeMapping')
    figure = nodes.new('ShaderNodeTexWave')
    wear = nodes.new('ShaderNodeTexNoise')
    rub = nodes.new('ShaderNodeMath')
    worn = nodes.new('ShaderNodeMapRange')
    paint_ramp = nodes.new('ShaderNodeValToRGB')
    wear_mix = nodes.new('ShaderNodeMix')
    gap_mix = nodes.new('ShaderNodeMix')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    planks.offset = 0.0
    planks.offset_frequency = 1
    scatter.operation = 'MULTIPLY_ADD'
    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SIN'
    figure.bands_direction = 'X'
    rub.operation = 'MULTIPLY_ADD'
    wear_mix.data_type = 'RGBA'
    gap_mix.data_type = 'RGBA'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], board_turn.inputs['Vector'])
    links.new(board_turn.outputs['Vector'], planks.inputs['Vector'])
    links.new(planks.outputs['Color'], scatter.inputs['Vector'])
    links.new(board_turn.outputs['Vector'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], grain_stretch.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(coords.outputs['Object'], wear.inputs['Vector'])
    links.new(figure.outputs['Fac'], rub.inputs['Value'])
    links.new(wear.outputs['Fac'], rub.inputs['Value_002'])
    links.new(rub.outputs['Value'], worn.inputs['Value'])
    links.new(wear.outputs['Fac'], paint_ramp.inputs['Fac'])
    links.new(worn.outputs['Result'], wear_mix.inputs['Factor'])
    links.new(paint_ramp.outputs['Color'], wear_mix.inputs['A'])
    links.new(planks.outputs['Fac'], gap_mix.inputs['Factor'])
    links.new(wear_mix.outputs['Result'], gap_mix.inputs['A'])
    links.new(worn.outputs['Result'], face.inputs['Value'])
    links.new(planks.outputs['Fac'], face.inputs['Value_001'])
    links.new(figure.outputs['Fac'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(gap_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    board_turn.inputs['Rotation'].default_value = [0.0, 0.0, 1.5708]
    planks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    planks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    planks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    planks.inputs['Scale'].default_value = 1.0
    planks.inputs['Mortar Size'].default_value = 0.003
    planks.inputs['Mortar Smooth'].default_value = 0.0
    planks.inputs['Bias'].default_value = 0.0
    planks.inputs['Brick Width'].default_value = 2.5
    planks.inputs['Row Height'].default_value = 0.12
    scatter.inputs['Vector_001'].default_value = [3.7, 9.1, 0.0]
    grain_stretch.inputs['Scale'].default_value = [1.0, 0.1, 1.0]
    figure.inputs['Scale'].default_value = 7.0
    figure.inputs['Distortion'].default_value = 9.0
    figure.inputs['Detail'].default_value = 3.0
    figure.inputs['Detail Scale'].default_value = 1.0
    figure.inputs['Detail Roughness'].default_value = 0.5
    wear.inputs['Scale'].default_value = 4.0
    wear.inputs['Detail'].default_value = 6.0
    wear.inputs['Roughness'].default_value = 0.5
    rub.inputs['Value_001'].default_value = 0.3
    worn.inputs['From Min'].default_value = 0.82
    worn.inputs['From Max'].default_value = 0.92
    worn.inputs['To Min'].default_value = 0.0
    worn.inputs['To Max'].default_value = 1.0
    paint_ramp.color_ramp.elements[0].position = 0.3
    paint_ramp.color_ramp.elements[0].color = [0.036, 0.098, 0.209, 1.0]
    paint_ramp.color_ramp.elements[1].position = 0.7
    paint_ramp.color_ramp.elements[1].color = [0.065, 0.153, 0.301, 1.0]
    wear_mix.inputs['B'].default_value = [0.254, 0.171, 0.091, 1.0]
    gap_mix.inputs['B'].default_value = [0.013, 0.019, 0.03, 1.0]
    relief.inputs['Value_001'].default_value = 0.1
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.6
    bsdf.inputs['Specular IOR Level'].default_value = 0.4

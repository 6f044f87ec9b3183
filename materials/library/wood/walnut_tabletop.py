# matfarm: dialect=named blender=5.0
# family: wood
# name: Walnut Tabletop
# tags: wood, walnut, dark, lacquered, glossy, boards, furniture, grain
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    turn = nodes.new('ShaderNodeMapping')
    boards = nodes.new('ShaderNodeTexBrick')
    scatter = nodes.new('ShaderNodeVectorMath')
    stretch = nodes.new('ShaderNodeMapping')
    figure = nodes.new('ShaderNodeTexWave')
    pores = nodes.new('ShaderNodeTexNoise')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    pore_ramp = nodes.new('ShaderNodeValToRGB')
    pore_mix = nodes.new('ShaderNodeMix')
    tint_ramp = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    scatter.operation = 'MULTIPLY_ADD'
    pore_mix.data_type = 'RGBA'
    pore_mix.blend_type = 'MULTIPLY'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    relief.operation = 'MULTIPLY_ADD'
    figure.wave_type = 'BANDS'
    figure.bands_direction = 'Y'
    figure.wave_profile = 'SIN'
    boards.offset = 0.0
    boards.offset_frequency = 2

    links.new(coords.outputs['Object'], turn.inputs['Vector'])
    links.new(turn.outputs['Vector'], boards.inputs['Vector'])
    links.new(boards.outputs['Color'], scatter.inputs['Vector'])
    links.new(turn.outputs['Vector'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(stretch.outputs['Vector'], pores.inputs['Vector'])
    links.new(figure.outputs['Fac'], wood_ramp.inputs['Fac'])
    links.new(pores.outputs['Fac'], pore_ramp.inputs['Fac'])
    links.new(wood_ramp.outputs['Color'], pore_mix.inputs['A'])
    links.new(pore_ramp.outputs['Color'], pore_mix.inputs['B'])
    links.new(boards.outputs['Color'], tint_ramp.inputs['Fac'])
    links.new(pore_mix.outputs['Result'], tint_mix.inputs['A'])
    links.new(tint_ramp.outputs['Color'], tint_mix.inputs['B'])
    links.new(tint_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(pores.outputs['Fac'], relief.inputs['Value'])
    links.new(boards.outputs['Fac'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Coat Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    turn.inputs['Rotation'].default_value = [0.0, 0.0, 1.5708]
    turn.inputs['Location'].default_value = [1.3, 0.0, 0.0]
    boards.inputs['Scale'].default_value = 1.0
    boards.inputs['Brick Width'].default_value = 4.0
    boards.inputs['Row Height'].default_value = 0.26
    boards.inputs['Mortar Size'].default_value = 0.003
    boards.inputs['Mortar Smooth'].default_value = 0.0
    boards.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    boards.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    boards.inputs['Mortar'].default_value = [0.2, 0.2, 0.2, 1.0]
    scatter.inputs['Vector_001'].default_value = [2.3, 5.9, 0.0]
    stretch.inputs['Scale'].default_value = [0.08, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 9.0
    figure.inputs['Distortion'].default_value = 9.0
    figure.inputs['Detail'].default_value = 5.0
    figure.inputs['Detail Scale'].default_value = 1.2
    figure.inputs['Detail Roughness'].default_value = 0.65
    pores.inputs['Scale'].default_value = 90.0
    pores.inputs['Detail'].default_value = 4.0
    wood_ramp.color_ramp.elements[0].position = 0.2
    wood_ramp.color_ramp.elements[0].color = [0.07, 0.035, 0.018, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.85
    wood_ramp.color_ramp.elements[1].color = [0.17, 0.085, 0.04, 1.0]
    pore_ramp.color_ramp.elements[0].position = 0.35
    pore_ramp.color_ramp.elements[0].color = [0.6, 0.55, 0.5, 1.0]
    pore_ramp.color_ramp.elements[1].position = 0.6
    pore_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    pore_mix.inputs['Factor'].default_value = 1.0
    tint_ramp.color_ramp.elements[0].color = [0.8, 0.75, 0.72, 1.0]
    tint_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.1
    bsdf.inputs['Roughness'].default_value = 0.45
    bsdf.inputs['Coat Weight'].default_value = 0.5
    bsdf.inputs['Coat Roughness'].default_value = 0.1
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.002

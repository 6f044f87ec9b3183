# matfarm: dialect=named blender=5.0
# family: wood
# name: Cherry Wood Panel
# tags: wood, cherry, reddish, brown, panel, furniture, fine grain, satin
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
    pores = nodes.new('ShaderNodeTexNoise')
    grain = nodes.new('ShaderNodeMath')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    board_tint = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    planks.offset = 0.0
    planks.offset_frequency = 1
    scatter.operation = 'MULTIPLY_ADD'
    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SIN'
    figure.bands_direction = 'Y'
    grain.operation = 'MULTIPLY_ADD'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], planks.inputs['Vector'])
    links.new(planks.outputs['Color'], scatter.inputs['Vector'])
    links.new(coords.outputs['Object'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], grain_stretch.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], pores.inputs['Vector'])
    links.new(pores.outputs['Fac'], grain.inputs['Value'])
    links.new(figure.outputs['Fac'], grain.inputs['Value_002'])
    links.new(grain.outputs['Value'], wood_ramp.inputs['Fac'])
    links.new(planks.outputs['Color'], board_tint.inputs['Fac'])
    links.new(wood_ramp.outputs['Color'], tint_mix.inputs['A'])
    links.new(board_tint.outputs['Color'], tint_mix.inputs['B'])
    links.new(grain.outputs['Value'], bump.inputs['Height'])
    links.new(tint_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    planks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    planks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    planks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    planks.inputs['Scale'].default_value = 1.0
    planks.inputs['Mortar Size'].default_value = 0.0
    planks.inputs['Mortar Smooth'].default_value = 0.0
    planks.inputs['Bias'].default_value = 0.0
    planks.inputs['Brick Width'].default_value = 4.0
    planks.inputs['Row Height'].default_value = 0.12
    scatter.inputs['Vector_001'].default_value = [3.7, 9.1, 0.0]
    grain_stretch.inputs['Scale'].default_value = [0.08, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 5.0
    figure.inputs['Distortion'].default_value = 8.0
    figure.inputs['Detail'].default_value = 4.0
    figure.inputs['Detail Scale'].default_value = 1.0
    figure.inputs['Detail Roughness'].default_value = 0.5
    pores.inputs['Scale'].default_value = 150.0
    pores.inputs['Detail'].default_value = 2.0
    pores.inputs['Roughness'].default_value = 0.5
    grain.inputs['Value_001'].default_value = 0.3
    wood_ramp.color_ramp.elements[0].position = 0.25
    wood_ramp.color_ramp.elements[0].color = [0.178, 0.036, 0.014, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.9
    wood_ramp.color_ramp.elements[1].color = [0.292, 0.063, 0.023, 1.0]
    board_tint.color_ramp.elements[0].position = 0.0
    board_tint.color_ramp.elements[0].color = [0.584, 0.456, 0.392, 1.0]
    board_tint.color_ramp.elements[1].position = 1.0
    board_tint.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.1
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.3
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.2
    bsdf.inputs['Coat Roughness'].default_value = 0.2

# matfarm: dialect=named blender=5.0
# family: wood
# name: Teak Boat Deck
# tags: wood, teak, deck, boat, caulking, black seams, golden brown, oiled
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
    oil = nodes.new('ShaderNodeTexNoise')
    grain = nodes.new('ShaderNodeMath')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    board_tint = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    caulk_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    planks.offset = 0.5
    planks.offset_frequency = 1
    scatter.operation = 'MULTIPLY_ADD'
    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SIN'
    figure.bands_direction = 'Y'
    grain.operation = 'MULTIPLY_ADD'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    caulk_mix.data_type = 'RGBA'
    relief.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], planks.inputs['Vector'])
    links.new(planks.outputs['Color'], scatter.inputs['Vector'])
    links.new(coords.outputs['Object'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], grain_stretch.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(coords.outputs['Object'], oil.inputs['Vector'])
    links.new(oil.outputs['Fac'], grain.inputs['Value'])
    links.new(figure.outputs['Fac'], grain.inputs['Value_002'])
    links.new(grain.outputs['Value'], wood_ramp.inputs['Fac'])
    links.new(planks.outputs['Color'], board_tint.inputs['Fac'])
    links.new(wood_ramp.outputs['Color'], tint_mix.inputs['A'])
    links.new(board_tint.outputs['Color'], tint_mix.inputs['B'])
    links.new(planks.outputs['Fac'], caulk_mix.inputs['Factor'])
    links.new(tint_mix.outputs['Result'], caulk_mix.inputs['A'])
    links.new(planks.outputs['Fac'], rough.inputs['Value'])
    links.new(figure.outputs['Fac'], relief.inputs['Value'])
    links.new(planks.outputs['Fac'], relief.inputs['Value_001'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(caulk_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    planks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    planks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    planks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    planks.inputs['Scale'].default_value = 1.0
    planks.inputs['Mortar Size'].default_value = 0.005
    planks.inputs['Mortar Smooth'].default_value = 0.0
    planks.inputs['Bias'].default_value = 0.0
    planks.inputs['Brick Width'].default_value = 3.0
    planks.inputs['Row Height'].default_value = 0.055
    scatter.inputs['Vector_001'].default_value = [3.7, 9.1, 0.0]
    grain_stretch.inputs['Scale'].default_value = [0.07, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 14.0
    figure.inputs['Distortion'].default_value = 6.0
    figure.inputs['Detail'].default_value = 3.0
    figure.inputs['Detail Scale'].default_value = 1.0
    figure.inputs['Detail Roughness'].default_value = 0.5
    oil.inputs['Scale'].default_value = 3.0
    oil.inputs['Detail'].default_value = 4.0
    oil.inputs['Roughness'].default_value = 0.5
    grain.inputs['Value_001'].default_value = 0.4
    wood_ramp.color_ramp.elements[0].position = 0.3
    wood_ramp.color_ramp.elements[0].color = [0.195, 0.076, 0.019, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.9
    wood_ramp.color_ramp.elements[1].color = [0.397, 0.184, 0.05, 1.0]
    board_tint.color_ramp.elements[0].position = 0.0
    board_tint.color_ramp.elements[0].color = [0.61, 0.474, 0.332, 1.0]
    board_tint.color_ramp.elements[1].position = 1.0
    board_tint.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    caulk_mix.inputs['B'].default_value = [0.004, 0.004, 0.003, 1.0]
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.6
    rough.inputs['To Max'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

# matfarm: dialect=named blender=5.0
# family: wood
# name: Oak Floor Planks
# tags: wood, oak, planks, floor, parquet, grain, satin, natural
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    planks = nodes.new('ShaderNodeTexBrick')
    scatter = nodes.new('ShaderNodeVectorMath')
    stretch = nodes.new('ShaderNodeMapping')
    figure = nodes.new('ShaderNodeTexWave')
    streaks = nodes.new('ShaderNodeTexNoise')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    streak_mix = nodes.new('ShaderNodeMix')
    tint_ramp = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    gap_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    rough_gap = nodes.new('ShaderNodeMath')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    scatter.operation = 'MULTIPLY_ADD'
    streak_mix.data_type = 'RGBA'
    streak_mix.blend_type = 'MULTIPLY'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    gap_mix.data_type = 'RGBA'
    rough_gap.operation = 'MAXIMUM'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'
    figure.wave_type = 'BANDS'
    figure.bands_direction = 'Y'
    figure.wave_profile = 'SAW'
    planks.offset = 0.37
    planks.offset_frequency = 2

    links.new(coords.outputs['Object'], planks.inputs['Vector'])
    links.new(planks.outputs['Color'], scatter.inputs['Vector'])
    links.new(coords.outputs['Object'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(stretch.outputs['Vector'], streaks.inputs['Vector'])
    links.new(figure.outputs['Fac'], wood_ramp.inputs['Fac'])
    links.new(wood_ramp.outputs['Color'], streak_mix.inputs['A'])
    links.new(streaks.outputs['Color'], streak_mix.inputs['B'])
    links.new(planks.outputs['Color'], tint_ramp.inputs['Fac'])
    links.new(streak_mix.outputs['Result'], tint_mix.inputs['A'])
    links.new(tint_ramp.outputs['Color'], tint_mix.inputs['B'])
    links.new(planks.outputs['Fac'], gap_mix.inputs['Factor'])
    links.new(tint_mix.outputs['Result'], gap_mix.inputs['A'])
    links.new(gap_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(figure.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], rough_gap.inputs['Value'])
    links.new(planks.outputs['Fac'], rough_gap.inputs['Value_001'])
    links.new(rough_gap.outputs['Value'], bsdf.inputs['Roughness'])
    links.new(planks.outputs['Fac'], face.inputs['Value_001'])
    links.new(figure.outputs['Fac'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    planks.inputs['Scale'].default_value = 1.0
    planks.inputs['Brick Width'].default_value = 1.25
    planks.inputs['Row Height'].default_value = 0.18
    planks.inputs['Mortar Size'].default_value = 0.003
    planks.inputs['Mortar Smooth'].default_value = 0.0
    planks.inputs['Bias'].default_value = 0.0
    planks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    planks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    planks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    scatter.inputs['Vector_001'].default_value = [3.1, 7.3, 0.0]
    stretch.inputs['Scale'].default_value = [0.12, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 10.0
    figure.inputs['Distortion'].default_value = 12.0
    figure.inputs['Detail'].default_value = 4.0
    figure.inputs['Detail Scale'].default_value = 1.5
    figure.inputs['Detail Roughness'].default_value = 0.6
    streaks.inputs['Scale'].default_value = 60.0
    streaks.inputs['Detail'].default_value = 6.0
    wood_ramp.color_ramp.elements[0].position = 0.1
    wood_ramp.color_ramp.elements[0].color = [0.36, 0.19, 0.075, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.9
    wood_ramp.color_ramp.elements[1].color = [0.16, 0.075, 0.025, 1.0]
    streak_mix.inputs['Factor'].default_value = 0.4
    tint_ramp.color_ramp.elements[0].color = [0.6, 0.52, 0.45, 1.0]
    tint_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    gap_mix.inputs['B'].default_value = [0.03, 0.02, 0.012, 1.0]
    rough.inputs['To Min'].default_value = 0.35
    rough.inputs['To Max'].default_value = 0.5
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.08
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.004

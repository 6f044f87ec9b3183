# matfarm: dialect=named blender=5.0
# family: wood
# name: Weathered Barn Wood
# tags: wood, weathered, grey, silver, barn, planks, rough, rustic, knots, cracks
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    turn = nodes.new('ShaderNodeMapping')
    planks = nodes.new('ShaderNodeTexBrick')
    scatter = nodes.new('ShaderNodeVectorMath')
    stretch = nodes.new('ShaderNodeMapping')
    grain = nodes.new('ShaderNodeTexWave')
    fibres = nodes.new('ShaderNodeTexNoise')
    knots = nodes.new('ShaderNodeTexVoronoi')
    knot_ramp = nodes.new('ShaderNodeValToRGB')
    grain_sum = nodes.new('ShaderNodeMath')
    dark = nodes.new('ShaderNodeMath')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    tint_ramp = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    gap_mix = nodes.new('ShaderNodeMix')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    scatter.operation = 'MULTIPLY_ADD'
    grain_sum.operation = 'MULTIPLY_ADD'
    dark.operation = 'MINIMUM'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    gap_mix.data_type = 'RGBA'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'
    grain.wave_type = 'BANDS'
    grain.bands_direction = 'Y'
    grain.wave_profile = 'SAW'
    planks.offset = 0.5
    planks.offset_frequency = 3

    links.new(coords.outputs['Object'], turn.inputs['Vector'])
    links.new(turn.outputs['Vector'], planks.inputs['Vector'])
    links.new(planks.outputs['Color'], scatter.inputs['Vector'])
    links.new(turn.outputs['Vector'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], grain.inputs['Vector'])
    links.new(stretch.outputs['Vector'], fibres.inputs['Vector'])
    links.new(scatter.outputs['Vector'], knots.inputs['Vector'])
    links.new(knots.outputs['Distance'], knot_ramp.inputs['Fac'])
    links.new(grain.outputs['Fac'], grain_sum.inputs['Value'])
    links.new(fibres.outputs['Fac'], grain_sum.inputs['Value_002'])
    links.new(grain_sum.outputs['Value'], dark.inputs['Value'])
    links.new(knot_ramp.outputs['Color'], dark.inputs['Value_001'])
    links.new(dark.outputs['Value'], wood_ramp.inputs['Fac'])
    links.new(planks.outputs['Color'], tint_ramp.inputs['Fac'])
    links.new(wood_ramp.outputs['Color'], tint_mix.inputs['A'])
    links.new(tint_ramp.outputs['Color'], tint_mix.inputs['B'])
    links.new(planks.outputs['Fac'], gap_mix.inputs['Factor'])
    links.new(tint_mix.outputs['Result'], gap_mix.inputs['A'])
    links.new(gap_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(planks.outputs['Fac'], face.inputs['Value_001'])
    links.new(dark.outputs['Value'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    turn.inputs['Rotation'].default_value = [0.0, 0.0, 1.5708]
    planks.inputs['Scale'].default_value = 1.0
    planks.inputs['Brick Width'].default_value = 1.9
    planks.inputs['Row Height'].default_value = 0.2
    planks.inputs['Mortar Size'].default_value = 0.008
    planks.inputs['Mortar Smooth'].default_value = 0.1
    planks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    planks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    planks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    scatter.inputs['Vector_001'].default_value = [4.7, 3.3, 0.0]
    stretch.inputs['Scale'].default_value = [0.1, 1.0, 1.0]
    grain.inputs['Scale'].default_value = 7.0
    grain.inputs['Distortion'].default_value = 10.0
    grain.inputs['Detail'].default_value = 6.0
    grain.inputs['Detail Scale'].default_value = 1.5
    grain.inputs['Detail Roughness'].default_value = 0.7
    fibres.inputs['Scale'].default_value = 45.0
    fibres.inputs['Detail'].default_value = 8.0
    fibres.inputs['Roughness'].default_value = 0.7
    knots.inputs['Scale'].default_value = 2.0
    knots.inputs['Randomness'].default_value = 1.0
    knot_ramp.color_ramp.elements[0].position = 0.02
    knot_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    knot_ramp.color_ramp.elements[1].position = 0.07
    knot_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    grain_sum.inputs['Value_001'].default_value = 0.6
    wood_ramp.color_ramp.elements[0].position = 0.35
    wood_ramp.color_ramp.elements[0].color = [0.04, 0.035, 0.03, 1.0]
    wood_ramp.color_ramp.elements[1].position = 1.0
    wood_ramp.color_ramp.elements[1].color = [0.21, 0.2, 0.185, 1.0]
    stop = wood_ramp.color_ramp.elements.new(0.7)
    stop.color = [0.1, 0.09, 0.08, 1.0]
    tint_ramp.color_ramp.elements[0].color = [0.8, 0.72, 0.62, 1.0]
    tint_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    gap_mix.inputs['B'].default_value = [0.01, 0.01, 0.01, 1.0]
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.35
    bsdf.inputs['Roughness'].default_value = 0.88
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.006

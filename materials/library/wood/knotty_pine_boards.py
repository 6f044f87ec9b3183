# matfarm: dialect=named blender=5.0
# family: wood
# name: Knotty Pine Boards
# tags: wood, pine, knotty, boards, yellow, orange, cabin, paneling, satin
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
    knots = nodes.new('ShaderNodeTexVoronoi')
    near_knot = nodes.new('ShaderNodeMapRange')
    swirl = nodes.new('ShaderNodeMath')
    figure = nodes.new('ShaderNodeTexWave')
    latewood = nodes.new('ShaderNodeMapRange')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    knot = nodes.new('ShaderNodeMapRange')
    knot_mix = nodes.new('ShaderNodeMix')
    plank_tint = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    gap_mix = nodes.new('ShaderNodeMix')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    planks.offset = 0.6
    planks.offset_frequency = 1
    scatter.operation = 'MULTIPLY_ADD'
    swirl.operation = 'MULTIPLY'
    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SAW'
    figure.bands_direction = 'Y'
    knot_mix.data_type = 'RGBA'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    gap_mix.data_type = 'RGBA'
    relief.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], planks.inputs['Vector'])
    links.new(planks.outputs['Color'], scatter.inputs['Vector'])
    links.new(coords.outputs['Object'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], grain_stretch.inputs['Vector'])
    links.new(coords.outputs['Object'], knots.inputs['Vector'])
    links.new(knots.outputs['Distance'], near_knot.inputs['Value'])
    links.new(near_knot.outputs['Result'], swirl.inputs['Value'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(swirl.outputs['Value'], figure.inputs['Phase Offset'])
    links.new(figure.outputs['Fac'], latewood.inputs['Value'])
    links.new(latewood.outputs['Result'], wood_ramp.inputs['Fac'])
    links.new(knots.outputs['Distance'], knot.inputs['Value'])
    links.new(knot.outputs['Result'], knot_mix.inputs['Factor'])
    links.new(wood_ramp.outputs['Color'], knot_mix.inputs['A'])
    links.new(planks.outputs['Color'], plank_tint.inputs['Fac'])
    links.new(knot_mix.outputs['Result'], tint_mix.inputs['A'])
    links.new(plank_tint.outputs['Color'], tint_mix.inputs['B'])
    links.new(planks.outputs['Fac'], gap_mix.inputs['Factor'])
    links.new(tint_mix.outputs['Result'], gap_mix.inputs['A'])
    links.new(latewood.outputs['Result'], relief.inputs['Value'])
    links.new(planks.outputs['Fac'], relief.inputs['Value_001'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(gap_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    planks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    planks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    planks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    planks.inputs['Scale'].default_value = 1.0
    planks.inputs['Mortar Size'].default_value = 0.003
    planks.inputs['Mortar Smooth'].default_value = 0.0
    planks.inputs['Bias'].default_value = 0.0
    planks.inputs['Brick Width'].default_value = 2.4
    planks.inputs['Row Height'].default_value = 0.14
    scatter.inputs['Vector_001'].default_value = [3.7, 9.1, 0.0]
    grain_stretch.inputs['Scale'].default_value = [0.12, 1.0, 1.0]
    knots.inputs['Scale'].default_value = 2.2
    knots.inputs['Randomness'].default_value = 1.0
    near_knot.inputs['From Min'].default_value = 0.0
    near_knot.inputs['From Max'].default_value = 0.3
    near_knot.inputs['To Min'].default_value = 1.0
    near_knot.inputs['To Max'].default_value = 0.0
    swirl.inputs['Value_001'].default_value = 8.0
    figure.inputs['Scale'].default_value = 7.0
    figure.inputs['Distortion'].default_value = 6.0
    figure.inputs['Detail'].default_value = 3.0
    figure.inputs['Detail Scale'].default_value = 1.0
    figure.inputs['Detail Roughness'].default_value = 0.5
    latewood.inputs['From Min'].default_value = 0.75
    latewood.inputs['From Max'].default_value = 0.95
    latewood.inputs['To Min'].default_value = 0.0
    latewood.inputs['To Max'].default_value = 1.0
    wood_ramp.color_ramp.elements[0].position = 0.0
    wood_ramp.color_ramp.elements[0].color = [0.672, 0.356, 0.107, 1.0]
    wood_ramp.color_ramp.elements[1].position = 1.0
    wood_ramp.color_ramp.elements[1].color = [0.323, 0.102, 0.019, 1.0]
    knot.inputs['From Min'].default_value = 0.09
    knot.inputs['From Max'].default_value = 0.13
    knot.inputs['To Min'].default_value = 1.0
    knot.inputs['To Max'].default_value = 0.0
    knot_mix.inputs['B'].default_value = [0.068, 0.023, 0.006, 1.0]
    plank_tint.color_ramp.elements[0].position = 0.0
    plank_tint.color_ramp.elements[0].color = [0.694, 0.546, 0.392, 1.0]
    plank_tint.color_ramp.elements[1].position = 1.0
    plank_tint.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    gap_mix.inputs['B'].default_value = [0.023, 0.01, 0.004, 1.0]
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.45
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

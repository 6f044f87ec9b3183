# matfarm: dialect=named blender=5.0
# family: brick
# name: Old Red Brick
# tags: brick, red, old, weathered, reclaimed, chipped edges, varied, recessed mortar, wall, masonry
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    bricks = nodes.new('ShaderNodeTexBrick')
    palette = nodes.new('ShaderNodeValToRGB')
    chips = nodes.new('ShaderNodeTexNoise')
    edge = nodes.new('ShaderNodeMath')
    joint = nodes.new('ShaderNodeMapRange')
    soot = nodes.new('ShaderNodeTexNoise')
    soot_ramp = nodes.new('ShaderNodeValToRGB')
    soot_mix = nodes.new('ShaderNodeMix')
    pits = nodes.new('ShaderNodeTexVoronoi')
    pit_ramp = nodes.new('ShaderNodeValToRGB')
    pit_mix = nodes.new('ShaderNodeMix')
    mortar_mix = nodes.new('ShaderNodeMix')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    bricks.offset = 0.5
    bricks.offset_frequency = 2
    edge.operation = 'MULTIPLY_ADD'
    soot_mix.data_type = 'RGBA'
    soot_mix.blend_type = 'MULTIPLY'
    pits.feature = 'F1'
    pit_mix.data_type = 'RGBA'
    pit_mix.blend_type = 'MULTIPLY'
    mortar_mix.data_type = 'RGBA'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], bricks.inputs['Vector'])
    links.new(bricks.outputs['Color'], palette.inputs['Fac'])
    links.new(coords.outputs['Object'], chips.inputs['Vector'])
    links.new(chips.outputs['Fac'], edge.inputs['Value'])
    links.new(bricks.outputs['Fac'], edge.inputs['Value_002'])
    links.new(edge.outputs['Value'], joint.inputs['Value'])
    links.new(coords.outputs['Object'], soot.inputs['Vector'])
    links.new(soot.outputs['Fac'], soot_ramp.inputs['Fac'])
    links.new(palette.outputs['Color'], soot_mix.inputs['A'])
    links.new(soot_ramp.outputs['Color'], soot_mix.inputs['B'])
    links.new(coords.outputs['Object'], pits.inputs['Vector'])
    links.new(pits.outputs['Distance'], pit_ramp.inputs['Fac'])
    links.new(soot_mix.outputs['Result'], pit_mix.inputs['A'])
    links.new(pit_ramp.outputs['Color'], pit_mix.inputs['B'])
    links.new(joint.outputs['Result'], mortar_mix.inputs['Factor'])
    links.new(pit_mix.outputs['Result'], mortar_mix.inputs['A'])
    links.new(mortar_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(chips.outputs['Fac'], height.inputs['Value'])
    links.new(joint.outputs['Result'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    bricks.inputs['Scale'].default_value = 1.0
    bricks.inputs['Brick Width'].default_value = 0.22
    bricks.inputs['Row Height'].default_value = 0.075
    bricks.inputs['Mortar Size'].default_value = 0.008
    bricks.inputs['Mortar Smooth'].default_value = 0.6
    bricks.inputs['Bias'].default_value = 0.0
    bricks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    bricks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    bricks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.09, 0.03, 0.02, 1.0]
    palette.color_ramp.elements[1].position = 1.0
    palette.color_ramp.elements[1].color = [0.3, 0.1, 0.05, 1.0]
    stop = palette.color_ramp.elements.new(0.3)
    stop.color = [0.2, 0.05, 0.03, 1.0]
    stop = palette.color_ramp.elements.new(0.6)
    stop.color = [0.26, 0.08, 0.04, 1.0]
    stop = palette.color_ramp.elements.new(0.85)
    stop.color = [0.22, 0.1, 0.06, 1.0]
    chips.inputs['Scale'].default_value = 25.0
    chips.inputs['Detail'].default_value = 6.0
    chips.inputs['Roughness'].default_value = 0.65
    edge.inputs['Value_001'].default_value = 0.5
    joint.inputs['From Min'].default_value = 0.5
    joint.inputs['From Max'].default_value = 0.75
    soot.inputs['Scale'].default_value = 3.0
    soot.inputs['Detail'].default_value = 8.0
    soot_ramp.color_ramp.elements[0].position = 0.45
    soot_ramp.color_ramp.elements[0].color = [1.0, 1.0, 1.0, 1.0]
    soot_ramp.color_ramp.elements[1].position = 0.75
    soot_ramp.color_ramp.elements[1].color = [0.35, 0.32, 0.3, 1.0]
    soot_mix.inputs['Factor'].default_value = 1.0
    pits.inputs['Scale'].default_value = 110.0
    pit_ramp.color_ramp.elements[0].position = 0.0
    pit_ramp.color_ramp.elements[0].color = [0.4, 0.38, 0.36, 1.0]
    pit_ramp.color_ramp.elements[1].position = 0.15
    pit_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    pit_mix.inputs['Factor'].default_value = 0.8
    mortar_mix.inputs['B'].default_value = [0.28, 0.26, 0.22, 1.0]
    height.inputs['Value_001'].default_value = 0.2
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.9
    bump.inputs['Distance'].default_value = -0.012

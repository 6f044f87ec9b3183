# matfarm: dialect=named blender=5.0
# family: brick
# name: Yellow Buff Brick
# tags: brick, yellow, buff, cream, sand-faced, speckled, running bond, light mortar, wall, masonry
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    bricks = nodes.new('ShaderNodeTexBrick')
    clay = nodes.new('ShaderNodeValToRGB')
    flecks = nodes.new('ShaderNodeTexVoronoi')
    fleck_ramp = nodes.new('ShaderNodeValToRGB')
    fleck_mix = nodes.new('ShaderNodeMix')
    fire = nodes.new('ShaderNodeTexNoise')
    fire_ramp = nodes.new('ShaderNodeValToRGB')
    fire_mix = nodes.new('ShaderNodeMix')
    mortar_mix = nodes.new('ShaderNodeMix')
    sand = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    bricks.offset = 0.5
    bricks.offset_frequency = 2
    flecks.feature = 'F1'
    fleck_mix.data_type = 'RGBA'
    fleck_mix.blend_type = 'MULTIPLY'
    fire_mix.data_type = 'RGBA'
    fire_mix.blend_type = 'MULTIPLY'
    mortar_mix.data_type = 'RGBA'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], bricks.inputs['Vector'])
    links.new(bricks.outputs['Color'], clay.inputs['Fac'])
    links.new(coords.outputs['Object'], flecks.inputs['Vector'])
    links.new(flecks.outputs['Distance'], fleck_ramp.inputs['Fac'])
    links.new(clay.outputs['Color'], fleck_mix.inputs['A'])
    links.new(fleck_ramp.outputs['Color'], fleck_mix.inputs['B'])
    links.new(coords.outputs['Object'], fire.inputs['Vector'])
    links.new(fire.outputs['Fac'], fire_ramp.inputs['Fac'])
    links.new(fleck_mix.outputs['Result'], fire_mix.inputs['A'])
    links.new(fire_ramp.outputs['Color'], fire_mix.inputs['B'])
    links.new(bricks.outputs['Fac'], mortar_mix.inputs['Factor'])
    links.new(fire_mix.outputs['Result'], mortar_mix.inputs['A'])
    links.new(mortar_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(coords.outputs['Object'], sand.inputs['Vector'])
    links.new(sand.outputs['Fac'], height.inputs['Value'])
    links.new(bricks.outputs['Fac'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    bricks.inputs['Scale'].default_value = 1.0
    bricks.inputs['Brick Width'].default_value = 0.215
    bricks.inputs['Row Height'].default_value = 0.075
    bricks.inputs['Mortar Size'].default_value = 0.009
    bricks.inputs['Mortar Smooth'].default_value = 0.3
    bricks.inputs['Bias'].default_value = 0.0
    bricks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    bricks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    bricks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    clay.color_ramp.elements[0].position = 0.0
    clay.color_ramp.elements[0].color = [0.36, 0.25, 0.11, 1.0]
    clay.color_ramp.elements[1].position = 1.0
    clay.color_ramp.elements[1].color = [0.55, 0.42, 0.22, 1.0]
    stop = clay.color_ramp.elements.new(0.5)
    stop.color = [0.48, 0.34, 0.15, 1.0]
    flecks.inputs['Scale'].default_value = 160.0
    fleck_ramp.color_ramp.elements[0].position = 0.0
    fleck_ramp.color_ramp.elements[0].color = [0.25, 0.18, 0.12, 1.0]
    fleck_ramp.color_ramp.elements[1].position = 0.12
    fleck_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    fleck_mix.inputs['Factor'].default_value = 1.0
    fire.inputs['Scale'].default_value = 8.0
    fire.inputs['Detail'].default_value = 6.0
    fire_ramp.color_ramp.elements[0].position = 0.5
    fire_ramp.color_ramp.elements[0].color = [1.0, 1.0, 1.0, 1.0]
    fire_ramp.color_ramp.elements[1].position = 0.75
    fire_ramp.color_ramp.elements[1].color = [0.75, 0.62, 0.5, 1.0]
    fire_mix.inputs['Factor'].default_value = 1.0
    mortar_mix.inputs['B'].default_value = [0.5, 0.47, 0.4, 1.0]
    sand.inputs['Scale'].default_value = 140.0
    sand.inputs['Detail'].default_value = 3.0
    height.inputs['Value_001'].default_value = 0.15
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = -0.008

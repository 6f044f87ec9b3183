# matfarm: dialect=named blender=5.0
# family: brick
# name: Charcoal Grey Brick
# tags: brick, grey, charcoal, dark, modern, engineering brick, running bond, dark mortar, wall
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    bricks = nodes.new('ShaderNodeTexBrick')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    sand = nodes.new('ShaderNodeTexNoise')
    sand_mix = nodes.new('ShaderNodeMix')
    mortar_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    bricks.offset = 0.5
    bricks.offset_frequency = 2
    sand_mix.data_type = 'RGBA'
    sand_mix.blend_type = 'OVERLAY'
    mortar_mix.data_type = 'RGBA'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], bricks.inputs['Vector'])
    links.new(bricks.outputs['Color'], tone_ramp.inputs['Fac'])
    links.new(mapping.outputs['Vector'], sand.inputs['Vector'])
    links.new(tone_ramp.outputs['Color'], sand_mix.inputs['A'])
    links.new(sand.outputs['Color'], sand_mix.inputs['B'])
    links.new(bricks.outputs['Fac'], mortar_mix.inputs['Factor'])
    links.new(sand_mix.outputs['Result'], mortar_mix.inputs['A'])
    links.new(mortar_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bricks.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(sand.outputs['Fac'], relief.inputs['Value'])
    links.new(bricks.outputs['Fac'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    bricks.inputs['Scale'].default_value = 1.0
    bricks.inputs['Brick Width'].default_value = 0.24
    bricks.inputs['Row Height'].default_value = 0.075
    bricks.inputs['Mortar Size'].default_value = 0.006
    bricks.inputs['Mortar Smooth'].default_value = 0.1
    bricks.inputs['Bias'].default_value = 0.0
    bricks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    bricks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    bricks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    tone_ramp.color_ramp.elements[0].position = 0.0
    tone_ramp.color_ramp.elements[0].color = [0.022, 0.022, 0.024, 1.0]
    tone_ramp.color_ramp.elements[1].position = 1.0
    tone_ramp.color_ramp.elements[1].color = [0.065, 0.065, 0.07, 1.0]
    stop = tone_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.04, 0.04, 0.043, 1.0]
    sand.inputs['Scale'].default_value = 120.0
    sand.inputs['Detail'].default_value = 3.0
    sand_mix.inputs['Factor'].default_value = 0.2
    mortar_mix.inputs['B'].default_value = [0.025, 0.025, 0.025, 1.0]
    rough.inputs['To Min'].default_value = 0.7
    rough.inputs['To Max'].default_value = 0.95
    relief.inputs['Value_001'].default_value = 0.05
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = -0.006

# matfarm: dialect=named blender=5.0
# family: brick
# name: London Stock Brick, English Bond
# tags: brick, yellow, london stock, english bond, headers, soot, weathered, masonry
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    bricks = nodes.new('ShaderNodeTexBrick')
    clay = nodes.new('ShaderNodeTexNoise')
    clay_ramp = nodes.new('ShaderNodeValToRGB')
    soot = nodes.new('ShaderNodeTexNoise')
    soot_ramp = nodes.new('ShaderNodeValToRGB')
    soot_mix = nodes.new('ShaderNodeMix')
    flecks = nodes.new('ShaderNodeTexVoronoi')
    fleck_ramp = nodes.new('ShaderNodeValToRGB')
    fleck_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    soot_mix.data_type = 'RGBA'
    soot_mix.blend_type = 'MULTIPLY'
    fleck_mix.data_type = 'RGBA'
    fleck_mix.blend_type = 'MIX'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'
    bricks.offset = 0.25
    bricks.offset_frequency = 2
    bricks.squash = 0.5
    bricks.squash_frequency = 2

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], bricks.inputs['Vector'])
    links.new(mapping.outputs['Vector'], clay.inputs['Vector'])
    links.new(mapping.outputs['Vector'], soot.inputs['Vector'])
    links.new(mapping.outputs['Vector'], flecks.inputs['Vector'])
    links.new(clay.outputs['Fac'], clay_ramp.inputs['Fac'])
    links.new(clay_ramp.outputs['Color'], bricks.inputs['Color1'])
    links.new(soot.outputs['Fac'], soot_ramp.inputs['Fac'])
    links.new(bricks.outputs['Color'], soot_mix.inputs['A'])
    links.new(soot_ramp.outputs['Color'], soot_mix.inputs['B'])
    links.new(flecks.outputs['Distance'], fleck_ramp.inputs['Fac'])
    links.new(fleck_ramp.outputs['Alpha'], fleck_mix.inputs['Factor'])
    links.new(soot_mix.outputs['Result'], fleck_mix.inputs['A'])
    links.new(fleck_ramp.outputs['Color'], fleck_mix.inputs['B'])
    links.new(fleck_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bricks.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bricks.outputs['Fac'], face.inputs['Value_001'])
    links.new(clay.outputs['Fac'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    bricks.inputs['Scale'].default_value = 1.0
    bricks.inputs['Brick Width'].default_value = 0.225
    bricks.inputs['Row Height'].default_value = 0.075
    bricks.inputs['Mortar Size'].default_value = 0.01
    bricks.inputs['Mortar Smooth'].default_value = 0.2
    bricks.inputs['Bias'].default_value = 0.1
    bricks.inputs['Color2'].default_value = [0.3, 0.2, 0.1, 1.0]
    bricks.inputs['Mortar'].default_value = [0.38, 0.36, 0.32, 1.0]
    clay.inputs['Scale'].default_value = 11.0
    clay.inputs['Detail'].default_value = 8.0
    clay.inputs['Roughness'].default_value = 0.6
    clay_ramp.color_ramp.elements[0].position = 0.3
    clay_ramp.color_ramp.elements[0].color = [0.36, 0.24, 0.11, 1.0]
    clay_ramp.color_ramp.elements[1].position = 0.7
    clay_ramp.color_ramp.elements[1].color = [0.55, 0.42, 0.22, 1.0]
    soot.inputs['Scale'].default_value = 7.0
    soot.inputs['Detail'].default_value = 6.0
    soot.inputs['Roughness'].default_value = 0.6
    soot_ramp.color_ramp.elements[0].position = 0.38
    soot_ramp.color_ramp.elements[0].color = [0.45, 0.4, 0.36, 1.0]
    soot_ramp.color_ramp.elements[1].position = 0.62
    soot_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    soot_mix.inputs['Factor'].default_value = 1.0
    flecks.inputs['Scale'].default_value = 60.0
    fleck_ramp.color_ramp.elements[0].position = 0.0
    fleck_ramp.color_ramp.elements[0].color = [0.08, 0.05, 0.04, 1.0]
    fleck_ramp.color_ramp.elements[0].alpha = 1.0
    fleck_ramp.color_ramp.elements[1].position = 0.12
    fleck_ramp.color_ramp.elements[1].color = [0.08, 0.05, 0.04, 1.0]
    fleck_ramp.color_ramp.elements[1].alpha = 0.0
    rough.inputs['To Min'].default_value = 0.85
    rough.inputs['To Max'].default_value = 0.97
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.3
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.01

# matfarm: dialect=named blender=5.0
# family: brick
# name: Basketweave Brick Paving
# tags: brick, basketweave, pavers, red, paving, patio, floor, pairs, sand joints, pattern
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    blocks = nodes.new('ShaderNodeMapping')
    local_v = nodes.new('ShaderNodeVectorMath')
    local = nodes.new('ShaderNodeSeparateXYZ')
    parity = nodes.new('ShaderNodeTexChecker')
    flat_x = nodes.new('ShaderNodeMath')
    flat_y = nodes.new('ShaderNodeMath')
    flat = nodes.new('ShaderNodeMath')
    tall_x = nodes.new('ShaderNodeMath')
    tall_y = nodes.new('ShaderNodeMath')
    tall = nodes.new('ShaderNodeMath')
    dist = nodes.new('ShaderNodeMix')
    joint = nodes.new('ShaderNodeMapRange')
    split = nodes.new('ShaderNodeMix')
    split_scaled = nodes.new('ShaderNodeVectorMath')
    brick_cell = nodes.new('ShaderNodeVectorMath')
    brick_rand = nodes.new('ShaderNodeTexWhiteNoise')
    clay = nodes.new('ShaderNodeValToRGB')
    grit = nodes.new('ShaderNodeTexNoise')
    grit_mix = nodes.new('ShaderNodeMix')
    surface = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    local_v.operation = 'FRACTION'
    flat_x.operation = 'PINGPONG'
    flat_y.operation = 'PINGPONG'
    flat.operation = 'MINIMUM'
    tall_x.operation = 'PINGPONG'
    tall_y.operation = 'PINGPONG'
    tall.operation = 'MINIMUM'
    dist.data_type = 'FLOAT'
    split.data_type = 'VECTOR'
    split_scaled.operation = 'MULTIPLY'
    brick_cell.operation = 'FLOOR'
    grit_mix.data_type = 'RGBA'
    grit_mix.blend_type = 'OVERLAY'
    surface.data_type = 'RGBA'

    links.new(coords.outputs['Object'], blocks.inputs['Vector'])
    links.new(blocks.outputs['Vector'], local_v.inputs['Vector'])
    links.new(local_v.outputs['Vector'], local.inputs['Vector'])
    links.new(blocks.outputs['Vector'], parity.inputs['Vector'])
    links.new(local.outputs['X'], flat_x.inputs['Value'])
    links.new(local.outputs['Y'], flat_y.inputs['Value'])
    links.new(flat_x.outputs['Value'], flat.inputs['Value'])
    links.new(flat_y.outputs['Value'], flat.inputs['Value_001'])
    links.new(local.outputs['X'], tall_x.inputs['Value'])
    links.new(local.outputs['Y'], tall_y.inputs['Value'])
    links.new(tall_x.outputs['Value'], tall.inputs['Value'])
    links.new(tall_y.outputs['Value'], tall.inputs['Value_001'])
    links.new(parity.outputs['Fac'], dist.inputs['Factor'])
    links.new(tall.outputs['Value'], dist.inputs['A'])
    links.new(flat.outputs['Value'], dist.inputs['B'])
    links.new(dist.outputs['Result'], joint.inputs['Value'])
    links.new(parity.outputs['Fac'], split.inputs['Factor'])
    links.new(blocks.outputs['Vector'], split_scaled.inputs['Vector'])
    links.new(split.outputs['Result'], split_scaled.inputs['Vector_001'])
    links.new(split_scaled.outputs['Vector'], brick_cell.inputs['Vector'])
    links.new(brick_cell.outputs['Vector'], brick_rand.inputs['Vector'])
    links.new(brick_rand.outputs['Value'], clay.inputs['Fac'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(clay.outputs['Color'], grit_mix.inputs['A'])
    links.new(grit.outputs['Color'], grit_mix.inputs['B'])
    links.new(joint.outputs['Result'], surface.inputs['Factor'])
    links.new(grit_mix.outputs['Result'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(joint.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    blocks.inputs['Scale'].default_value = [5.0, 5.0, 1.0]
    parity.inputs['Scale'].default_value = 1.0
    flat_x.inputs['Value_001'].default_value = 0.5
    flat_y.inputs['Value_001'].default_value = 0.25
    tall_x.inputs['Value_001'].default_value = 0.25
    tall_y.inputs['Value_001'].default_value = 0.5
    joint.inputs['From Min'].default_value = 0.015
    joint.inputs['From Max'].default_value = 0.035
    split.inputs['A'].default_value = [2.0, 1.0, 1.0]
    split.inputs['B'].default_value = [1.0, 2.0, 1.0]
    clay.color_ramp.elements[0].position = 0.0
    clay.color_ramp.elements[0].color = [0.15, 0.045, 0.025, 1.0]
    clay.color_ramp.elements[1].position = 1.0
    clay.color_ramp.elements[1].color = [0.32, 0.11, 0.055, 1.0]
    stop = clay.color_ramp.elements.new(0.45)
    stop.color = [0.24, 0.07, 0.035, 1.0]
    grit.inputs['Scale'].default_value = 60.0
    grit.inputs['Detail'].default_value = 4.0
    grit_mix.inputs['Factor'].default_value = 0.2
    surface.inputs['A'].default_value = [0.3, 0.27, 0.22, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.006

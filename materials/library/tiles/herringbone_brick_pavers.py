# matfarm: dialect=named blender=5.0
# family: tiles
# name: Herringbone Brick Pavers
# tags: tiles, pavers, herringbone, brick, red, terracotta, paving, patio, path, sand joints
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grid = nodes.new('ShaderNodeMapping')
    cell_floor = nodes.new('ShaderNodeVectorMath')
    cell_frac = nodes.new('ShaderNodeVectorMath')
    cell_ij = nodes.new('ShaderNodeSeparateXYZ')
    local = nodes.new('ShaderNodeSeparateXYZ')
    diag = nodes.new('ShaderNodeMath')
    phase = nodes.new('ShaderNodeMath')
    is_flat = nodes.new('ShaderNodeMath')
    along_h = nodes.new('ShaderNodeMath')
    end_h = nodes.new('ShaderNodeMath')
    side_h = nodes.new('ShaderNodeMath')
    dist_h = nodes.new('ShaderNodeMath')
    shift_v = nodes.new('ShaderNodeMath')
    along_v = nodes.new('ShaderNodeMath')
    end_v = nodes.new('ShaderNodeMath')
    side_v = nodes.new('ShaderNodeMath')
    dist_v = nodes.new('ShaderNodeMath')
    dist = nodes.new('ShaderNodeMix')
    joint = nodes.new('ShaderNodeMapRange')
    id_gain = nodes.new('ShaderNodeMath')
    id_base = nodes.new('ShaderNodeMath')
    brick_id = nodes.new('ShaderNodeMath')
    brick_rand = nodes.new('ShaderNodeTexWhiteNoise')
    clay = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    cell_floor.operation = 'FLOOR'
    cell_frac.operation = 'FRACTION'
    diag.operation = 'SUBTRACT'
    phase.operation = 'WRAP'
    is_flat.operation = 'LESS_THAN'
    along_h.operation = 'ADD'
    end_h.operation = 'PINGPONG'
    side_h.operation = 'PINGPONG'
    dist_h.operation = 'MINIMUM'
    shift_v.operation = 'MULTIPLY_ADD'
    along_v.operation = 'ADD'
    end_v.operation = 'PINGPONG'
    side_v.operation = 'PINGPONG'
    dist_v.operation = 'MINIMUM'
    dist.data_type = 'FLOAT'
    id_gain.operation = 'MULTIPLY_ADD'
    id_base.operation = 'MULTIPLY_ADD'
    brick_id.operation = 'MULTIPLY_ADD'
    brick_rand.noise_dimensions = '1D'
    surface.data_type = 'RGBA'

    links.new(coords.outputs['Object'], grid.inputs['Vector'])
    links.new(grid.outputs['Vector'], cell_floor.inputs['Vector'])
    links.new(grid.outputs['Vector'], cell_frac.inputs['Vector'])
    links.new(cell_floor.outputs['Vector'], cell_ij.inputs['Vector'])
    links.new(cell_frac.outputs['Vector'], local.inputs['Vector'])
    links.new(cell_ij.outputs['X'], diag.inputs['Value'])
    links.new(cell_ij.outputs['Y'], diag.inputs['Value_001'])
    links.new(diag.outputs['Value'], phase.inputs['Value'])
    links.new(phase.outputs['Value'], is_flat.inputs['Value'])
    links.new(local.outputs['X'], along_h.inputs['Value'])
    links.new(phase.outputs['Value'], along_h.inputs['Value_001'])
    links.new(along_h.outputs['Value'], end_h.inputs['Value'])
    links.new(local.outputs['Y'], side_h.inputs['Value'])
    links.new(end_h.outputs['Value'], dist_h.inputs['Value'])
    links.new(side_h.outputs['Value'], dist_h.inputs['Value_001'])
    links.new(phase.outputs['Value'], shift_v.inputs['Value'])
    links.new(local.outputs['Y'], along_v.inputs['Value'])
    links.new(shift_v.outputs['Value'], along_v.inputs['Value_001'])
    links.new(along_v.outputs['Value'], end_v.inputs['Value'])
    links.new(local.outputs['X'], side_v.inputs['Value'])
    links.new(end_v.outputs['Value'], dist_v.inputs['Value'])
    links.new(side_v.outputs['Value'], dist_v.inputs['Value_001'])
    links.new(is_flat.outputs['Value'], dist.inputs['Factor'])
    links.new(dist_v.outputs['Value'], dist.inputs['A'])
    links.new(dist_h.outputs['Value'], dist.inputs['B'])
    links.new(dist.outputs['Result'], joint.inputs['Value'])
    links.new(is_flat.outputs['Value'], id_gain.inputs['Value'])
    links.new(cell_ij.outputs['Y'], id_base.inputs['Value'])
    links.new(cell_ij.outputs['X'], id_base.inputs['Value_002'])
    links.new(phase.outputs['Value'], brick_id.inputs['Value'])
    links.new(id_gain.outputs['Value'], brick_id.inputs['Value_001'])
    links.new(id_base.outputs['Value'], brick_id.inputs['Value_002'])
    links.new(brick_id.outputs['Value'], brick_rand.inputs['W'])
    links.new(brick_rand.outputs['Value'], clay.inputs['Fac'])
    links.new(joint.outputs['Result'], surface.inputs['Factor'])
    links.new(clay.outputs['Color'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(joint.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grid.inputs['Rotation'].default_value = [0.0, 0.0, 0.785]
    grid.inputs['Scale'].default_value = [10.0, 10.0, 1.0]
    phase.inputs['Value_001'].default_value = 4.0
    phase.inputs['Value_002'].default_value = 0.0
    is_flat.inputs['Value_001'].default_value = 1.5
    end_h.inputs['Value_001'].default_value = 1.0
    side_h.inputs['Value_001'].default_value = 0.5
    shift_v.inputs['Value_001'].default_value = -1.0
    shift_v.inputs['Value_002'].default_value = 3.0
    end_v.inputs['Value_001'].default_value = 1.0
    side_v.inputs['Value_001'].default_value = 0.5
    joint.inputs['From Min'].default_value = 0.03
    joint.inputs['From Max'].default_value = 0.07
    id_gain.inputs['Value_001'].default_value = -38.0
    id_gain.inputs['Value_002'].default_value = 37.0
    id_base.inputs['Value_001'].default_value = 37.0
    clay.color_ramp.elements[0].position = 0.0
    clay.color_ramp.elements[0].color = [0.18, 0.05, 0.025, 1.0]
    clay.color_ramp.elements[1].position = 1.0
    clay.color_ramp.elements[1].color = [0.27, 0.09, 0.045, 1.0]
    stop = clay.color_ramp.elements.new(0.5)
    stop.color = [0.2, 0.06, 0.028, 1.0]
    surface.inputs['A'].default_value = [0.22, 0.2, 0.17, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.006

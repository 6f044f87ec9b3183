# matfarm: dialect=named blender=5.0
# family: tiles
# name: White Hexagon Tiles
# tags: tiles, hexagon, hex, white, matte, porcelain, grey grout, bathroom floor, geometric
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grid = nodes.new('ShaderNodeMapping')
    local_a = nodes.new('ShaderNodeVectorMath')
    shifted = nodes.new('ShaderNodeVectorMath')
    local_b = nodes.new('ShaderNodeVectorMath')
    len_a = nodes.new('ShaderNodeVectorMath')
    len_b = nodes.new('ShaderNodeVectorMath')
    a_nearer = nodes.new('ShaderNodeMath')
    local = nodes.new('ShaderNodeMix')
    folded = nodes.new('ShaderNodeVectorMath')
    slant = nodes.new('ShaderNodeVectorMath')
    side = nodes.new('ShaderNodeVectorMath')
    hex_dist = nodes.new('ShaderNodeMath')
    grout = nodes.new('ShaderNodeMapRange')
    centre = nodes.new('ShaderNodeVectorMath')
    tile_rand = nodes.new('ShaderNodeTexWhiteNoise')
    tint = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    local_a.operation = 'WRAP'
    shifted.operation = 'ADD'
    local_b.operation = 'WRAP'
    len_a.operation = 'LENGTH'
    len_b.operation = 'LENGTH'
    a_nearer.operation = 'LESS_THAN'
    local.data_type = 'VECTOR'
    folded.operation = 'ABSOLUTE'
    slant.operation = 'DOT_PRODUCT'
    side.operation = 'DOT_PRODUCT'
    hex_dist.operation = 'MAXIMUM'
    centre.operation = 'SUBTRACT'
    surface.data_type = 'RGBA'

    links.new(coords.outputs['Object'], grid.inputs['Vector'])
    links.new(grid.outputs['Vector'], local_a.inputs['Vector'])
    links.new(grid.outputs['Vector'], shifted.inputs['Vector'])
    links.new(shifted.outputs['Vector'], local_b.inputs['Vector'])
    links.new(local_a.outputs['Vector'], len_a.inputs['Vector'])
    links.new(local_b.outputs['Vector'], len_b.inputs['Vector'])
    links.new(len_a.outputs['Value'], a_nearer.inputs['Value'])
    links.new(len_b.outputs['Value'], a_nearer.inputs['Value_001'])
    links.new(a_nearer.outputs['Value'], local.inputs['Factor'])
    links.new(local_b.outputs['Vector'], local.inputs['A'])
    links.new(local_a.outputs['Vector'], local.inputs['B'])
    links.new(local.outputs['Result'], folded.inputs['Vector'])
    links.new(folded.outputs['Vector'], slant.inputs['Vector'])
    links.new(folded.outputs['Vector'], side.inputs['Vector'])
    links.new(slant.outputs['Value'], hex_dist.inputs['Value'])
    links.new(side.outputs['Value'], hex_dist.inputs['Value_001'])
    links.new(hex_dist.outputs['Value'], grout.inputs['Value'])
    links.new(grid.outputs['Vector'], centre.inputs['Vector'])
    links.new(local.outputs['Result'], centre.inputs['Vector_001'])
    links.new(centre.outputs['Vector'], tile_rand.inputs['Vector'])
    links.new(tile_rand.outputs['Value'], tint.inputs['Fac'])
    links.new(grout.outputs['Result'], surface.inputs['Factor'])
    links.new(tint.outputs['Color'], surface.inputs['A'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(grout.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(grout.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grid.inputs['Scale'].default_value = [12.0, 12.0, 1.0]
    local_a.inputs['Vector_001'].default_value = [0.5, 0.866, 1.0]
    local_a.inputs['Vector_002'].default_value = [-0.5, -0.866, -1.0]
    shifted.inputs['Vector_001'].default_value = [0.5, 0.866, 0.0]
    local_b.inputs['Vector_001'].default_value = [0.5, 0.866, 1.0]
    local_b.inputs['Vector_002'].default_value = [-0.5, -0.866, -1.0]
    slant.inputs['Vector_001'].default_value = [0.5, 0.866, 0.0]
    side.inputs['Vector_001'].default_value = [1.0, 0.0, 0.0]
    grout.inputs['From Min'].default_value = 0.47
    grout.inputs['From Max'].default_value = 0.485
    tint.color_ramp.elements[0].position = 0.0
    tint.color_ramp.elements[0].color = [0.66, 0.66, 0.64, 1.0]
    tint.color_ramp.elements[1].position = 1.0
    tint.color_ramp.elements[1].color = [0.74, 0.74, 0.72, 1.0]
    surface.inputs['B'].default_value = [0.22, 0.22, 0.21, 1.0]
    rough.inputs['To Min'].default_value = 0.45
    rough.inputs['To Max'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = -0.003

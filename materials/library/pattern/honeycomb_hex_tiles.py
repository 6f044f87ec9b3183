# matfarm: dialect=named blender=5.0
# family: pattern
# name: Honeycomb Hex Tiles
# tags: pattern, hexagon, honeycomb, tiles, geometric, multicolour, stylised, grout
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grid = nodes.new('ShaderNodeMapping')
    shifted = nodes.new('ShaderNodeVectorMath')
    centre_a = nodes.new('ShaderNodeVectorMath')
    offset_a = nodes.new('ShaderNodeVectorMath')
    corner_b = nodes.new('ShaderNodeVectorMath')
    local_b = nodes.new('ShaderNodeVectorMath')
    offset_b = nodes.new('ShaderNodeVectorMath')
    length_a = nodes.new('ShaderNodeVectorMath')
    length_b = nodes.new('ShaderNodeVectorMath')
    nearer_a = nodes.new('ShaderNodeMath')
    offset = nodes.new('ShaderNodeMix')
    centre = nodes.new('ShaderNodeVectorMath')
    cell_id = nodes.new('ShaderNodeTexWhiteNoise')
    palette = nodes.new('ShaderNodeValToRGB')
    folded = nodes.new('ShaderNodeVectorMath')
    side = nodes.new('ShaderNodeVectorMath')
    flat = nodes.new('ShaderNodeVectorMath')
    hex_dist = nodes.new('ShaderNodeMath')
    grout = nodes.new('ShaderNodeMapRange')
    grout_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    shifted.operation = 'ADD'
    centre_a.operation = 'SNAP'
    offset_a.operation = 'SUBTRACT'
    corner_b.operation = 'SNAP'
    local_b.operation = 'SUBTRACT'
    offset_b.operation = 'SUBTRACT'
    length_a.operation = 'LENGTH'
    length_b.operation = 'LENGTH'
    nearer_a.operation = 'LESS_THAN'
    offset.data_type = 'VECTOR'
    centre.operation = 'SUBTRACT'
    folded.operation = 'ABSOLUTE'
    side.operation = 'DOT_PRODUCT'
    flat.operation = 'DOT_PRODUCT'
    hex_dist.operation = 'MAXIMUM'
    grout_mix.data_type = 'RGBA'
    palette.color_ramp.interpolation = 'CONSTANT'

    links.new(coords.outputs['Object'], grid.inputs['Vector'])
    links.new(grid.outputs['Vector'], shifted.inputs['Vector'])
    links.new(shifted.outputs['Vector'], centre_a.inputs['Vector'])
    links.new(grid.outputs['Vector'], offset_a.inputs['Vector'])
    links.new(centre_a.outputs['Vector'], offset_a.inputs['Vector_001'])
    links.new(grid.outputs['Vector'], corner_b.inputs['Vector'])
    links.new(grid.outputs['Vector'], local_b.inputs['Vector'])
    links.new(corner_b.outputs['Vector'], local_b.inputs['Vector_001'])
    links.new(local_b.outputs['Vector'], offset_b.inputs['Vector'])
    links.new(offset_a.outputs['Vector'], length_a.inputs['Vector'])
    links.new(offset_b.outputs['Vector'], length_b.inputs['Vector'])
    links.new(length_a.outputs['Value'], nearer_a.inputs['Value'])
    links.new(length_b.outputs['Value'], nearer_a.inputs['Value_001'])
    links.new(nearer_a.outputs['Value'], offset.inputs['Factor'])
    links.new(offset_b.outputs['Vector'], offset.inputs['A'])
    links.new(offset_a.outputs['Vector'], offset.inputs['B'])
    links.new(grid.outputs['Vector'], centre.inputs['Vector'])
    links.new(offset.outputs['Result'], centre.inputs['Vector_001'])
    links.new(centre.outputs['Vector'], cell_id.inputs['Vector'])
    links.new(cell_id.outputs['Value'], palette.inputs['Fac'])
    links.new(offset.outputs['Result'], folded.inputs['Vector'])
    links.new(folded.outputs['Vector'], side.inputs['Vector'])
    links.new(folded.outputs['Vector'], flat.inputs['Vector'])
    links.new(side.outputs['Value'], hex_dist.inputs['Value'])
    links.new(flat.outputs['Value'], hex_dist.inputs['Value_001'])
    links.new(hex_dist.outputs['Value'], grout.inputs['Value'])
    links.new(grout.outputs['Result'], grout_mix.inputs['Factor'])
    links.new(palette.outputs['Color'], grout_mix.inputs['A'])
    links.new(grout_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(grout.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grid.inputs['Scale'].default_value = [8.0, 8.0, 0.0]
    shifted.inputs['Vector_001'].default_value = [0.5, 0.866, 0.0]
    centre_a.inputs['Vector_001'].default_value = [1.0, 1.732, 1.0]
    corner_b.inputs['Vector_001'].default_value = [1.0, 1.732, 1.0]
    offset_b.inputs['Vector_001'].default_value = [0.5, 0.866, 0.0]
    side.inputs['Vector_001'].default_value = [0.5, 0.866, 0.0]
    flat.inputs['Vector_001'].default_value = [1.0, 0.0, 0.0]
    grout.inputs['From Min'].default_value = 0.45
    grout.inputs['From Max'].default_value = 0.47
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.02, 0.15, 0.16, 1.0]
    palette.color_ramp.elements[1].position = 0.75
    palette.color_ramp.elements[1].color = [0.75, 0.72, 0.64, 1.0]
    stop = palette.color_ramp.elements.new(0.3)
    stop.color = [0.6, 0.35, 0.05, 1.0]
    stop = palette.color_ramp.elements.new(0.55)
    stop.color = [0.05, 0.05, 0.06, 1.0]
    grout_mix.inputs['B'].default_value = [0.35, 0.34, 0.32, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.3
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.003

# matfarm: dialect=named blender=5.0
# family: tiles
# name: Encaustic Pattern Tiles
# tags: tiles, encaustic, cement tiles, patterned, moroccan, navy, cream, terracotta, matte, floor
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grid = nodes.new('ShaderNodeMapping')
    cell = nodes.new('ShaderNodeVectorMath')
    centred = nodes.new('ShaderNodeVectorMath')
    folded = nodes.new('ShaderNodeVectorMath')
    axes = nodes.new('ShaderNodeSeparateXYZ')
    diamond = nodes.new('ShaderNodeMath')
    petals = nodes.new('ShaderNodeMath')
    ring = nodes.new('ShaderNodeVectorMath')
    blend = nodes.new('ShaderNodeMath')
    motif = nodes.new('ShaderNodeMath')
    palette = nodes.new('ShaderNodeValToRGB')
    square = nodes.new('ShaderNodeMath')
    grout = nodes.new('ShaderNodeMapRange')
    wear = nodes.new('ShaderNodeTexNoise')
    wear_mix = nodes.new('ShaderNodeMix')
    surface = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    cell.operation = 'FRACTION'
    centred.operation = 'SUBTRACT'
    folded.operation = 'ABSOLUTE'
    diamond.operation = 'ADD'
    petals.operation = 'MULTIPLY'
    ring.operation = 'LENGTH'
    blend.operation = 'MULTIPLY_ADD'
    motif.operation = 'MULTIPLY_ADD'
    palette.color_ramp.interpolation = 'CONSTANT'
    square.operation = 'MAXIMUM'
    wear_mix.data_type = 'RGBA'
    wear_mix.blend_type = 'OVERLAY'
    surface.data_type = 'RGBA'

    links.new(coords.outputs['Object'], grid.inputs['Vector'])
    links.new(grid.outputs['Vector'], cell.inputs['Vector'])
    links.new(cell.outputs['Vector'], centred.inputs['Vector'])
    links.new(centred.outputs['Vector'], folded.inputs['Vector'])
    links.new(folded.outputs['Vector'], axes.inputs['Vector'])
    links.new(axes.outputs['X'], diamond.inputs['Value'])
    links.new(axes.outputs['Y'], diamond.inputs['Value_001'])
    links.new(axes.outputs['X'], petals.inputs['Value'])
    links.new(axes.outputs['Y'], petals.inputs['Value_001'])
    links.new(centred.outputs['Vector'], ring.inputs['Vector'])
    links.new(diamond.outputs['Value'], blend.inputs['Value'])
    links.new(ring.outputs['Value'], blend.inputs['Value_002'])
    links.new(petals.outputs['Value'], motif.inputs['Value'])
    links.new(blend.outputs['Value'], motif.inputs['Value_002'])
    links.new(motif.outputs['Value'], palette.inputs['Fac'])
    links.new(axes.outputs['X'], square.inputs['Value'])
    links.new(axes.outputs['Y'], square.inputs['Value_001'])
    links.new(square.outputs['Value'], grout.inputs['Value'])
    links.new(coords.outputs['Object'], wear.inputs['Vector'])
    links.new(palette.outputs['Color'], wear_mix.inputs['A'])
    links.new(wear.outputs['Color'], wear_mix.inputs['B'])
    links.new(grout.outputs['Result'], surface.inputs['Factor'])
    links.new(wear_mix.outputs['Result'], surface.inputs['A'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(grout.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grid.inputs['Scale'].default_value = [5.0, 5.0, 1.0]
    centred.inputs['Vector_001'].default_value = [0.5, 0.5, 0.0]
    blend.inputs['Value_001'].default_value = 0.45
    motif.inputs['Value_001'].default_value = 2.5
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.02, 0.04, 0.1, 1.0]
    palette.color_ramp.elements[1].position = 0.78
    palette.color_ramp.elements[1].color = [0.02, 0.04, 0.1, 1.0]
    stop = palette.color_ramp.elements.new(0.12)
    stop.color = [0.6, 0.55, 0.45, 1.0]
    stop = palette.color_ramp.elements.new(0.28)
    stop.color = [0.36, 0.1, 0.04, 1.0]
    stop = palette.color_ramp.elements.new(0.4)
    stop.color = [0.6, 0.55, 0.45, 1.0]
    stop = palette.color_ramp.elements.new(0.58)
    stop.color = [0.12, 0.2, 0.24, 1.0]
    stop = palette.color_ramp.elements.new(0.68)
    stop.color = [0.6, 0.55, 0.45, 1.0]
    grout.inputs['From Min'].default_value = 0.488
    grout.inputs['From Max'].default_value = 0.496
    wear.inputs['Scale'].default_value = 12.0
    wear.inputs['Detail'].default_value = 6.0
    wear_mix.inputs['Factor'].default_value = 0.2
    surface.inputs['B'].default_value = [0.3, 0.28, 0.25, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.6
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = -0.002

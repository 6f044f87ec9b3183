# matfarm: dialect=named blender=5.0
# family: tiles
# name: White Square Tiles
# tags: tiles, square, white, glossy, ceramic, grey grout, bathroom, wall, grid
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    tiles = nodes.new('ShaderNodeTexBrick')
    shade = nodes.new('ShaderNodeValToRGB')
    rough = nodes.new('ShaderNodeMapRange')
    glaze = nodes.new('ShaderNodeTexNoise')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    tiles.offset = 0.0
    tiles.offset_frequency = 1
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], tiles.inputs['Vector'])
    links.new(tiles.outputs['Color'], shade.inputs['Fac'])
    links.new(shade.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(tiles.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(coords.outputs['Object'], glaze.inputs['Vector'])
    links.new(glaze.outputs['Fac'], relief.inputs['Value'])
    links.new(tiles.outputs['Fac'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    # the pattern in 25x coordinates (the same tiles): a mortar of 0.075 keeps its lines when
    # augmentation takes its smallest step (0.05) off it; 0.003 did not
    tiles.inputs['Scale'].default_value = 25.0
    tiles.inputs['Brick Width'].default_value = 3.75
    tiles.inputs['Row Height'].default_value = 3.75
    tiles.inputs['Mortar Size'].default_value = 0.075
    tiles.inputs['Mortar Smooth'].default_value = 0.3
    tiles.inputs['Bias'].default_value = 0.0
    tiles.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    tiles.inputs['Color2'].default_value = [0.8, 0.8, 0.8, 1.0]
    tiles.inputs['Mortar'].default_value = [0.0, 0.0, 0.0, 1.0]
    shade.color_ramp.elements[0].position = 0.0
    shade.color_ramp.elements[0].color = [0.2, 0.2, 0.19, 1.0]
    shade.color_ramp.elements[1].position = 0.8
    shade.color_ramp.elements[1].color = [0.72, 0.72, 0.7, 1.0]
    stop = shade.color_ramp.elements.new(1.0)
    stop.color = [0.78, 0.78, 0.76, 1.0]
    rough.inputs['To Min'].default_value = 0.08
    rough.inputs['To Max'].default_value = 0.9
    glaze.inputs['Scale'].default_value = 5.0
    glaze.inputs['Detail'].default_value = 2.0
    relief.inputs['Value_001'].default_value = -0.03
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.4
    bsdf.inputs['Coat Roughness'].default_value = 0.03
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = -0.003

# matfarm: dialect=named blender=5.0
# family: tiles
# name: Black Gloss Square Tiles
# tags: tiles, square, black, glossy, ceramic, light grout, wall, kitchen, modern
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    tiles = nodes.new('ShaderNodeTexBrick')
    glaze = nodes.new('ShaderNodeTexNoise')
    glaze_ramp = nodes.new('ShaderNodeValToRGB')
    rough = nodes.new('ShaderNodeMapRange')
    wave = nodes.new('ShaderNodeTexNoise')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    tiles.offset = 0.0
    tiles.offset_frequency = 1
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], tiles.inputs['Vector'])
    links.new(coords.outputs['Object'], glaze.inputs['Vector'])
    links.new(glaze.outputs['Fac'], glaze_ramp.inputs['Fac'])
    links.new(glaze_ramp.outputs['Color'], tiles.inputs['Color1'])
    links.new(glaze_ramp.outputs['Color'], tiles.inputs['Color2'])
    links.new(tiles.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(tiles.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(coords.outputs['Object'], wave.inputs['Vector'])
    links.new(wave.outputs['Fac'], relief.inputs['Value'])
    links.new(tiles.outputs['Fac'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    # the pattern in 25x coordinates (the same tiles): a mortar of 0.1 keeps its lines when
    # augmentation takes its smallest step (0.05) off it; 0.004 did not
    tiles.inputs['Scale'].default_value = 25.0
    tiles.inputs['Brick Width'].default_value = 5.0
    tiles.inputs['Row Height'].default_value = 5.0
    tiles.inputs['Mortar Size'].default_value = 0.1
    tiles.inputs['Mortar Smooth'].default_value = 0.4
    tiles.inputs['Mortar'].default_value = [0.45, 0.44, 0.42, 1.0]
    glaze.inputs['Scale'].default_value = 3.0
    glaze.inputs['Detail'].default_value = 4.0
    glaze_ramp.color_ramp.elements[0].position = 0.3
    glaze_ramp.color_ramp.elements[0].color = [0.008, 0.008, 0.009, 1.0]
    glaze_ramp.color_ramp.elements[1].position = 0.7
    glaze_ramp.color_ramp.elements[1].color = [0.02, 0.02, 0.022, 1.0]
    rough.inputs['To Min'].default_value = 0.05
    rough.inputs['To Max'].default_value = 0.85
    wave.inputs['Scale'].default_value = 2.5
    wave.inputs['Detail'].default_value = 2.0
    relief.inputs['Value_001'].default_value = -0.04
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.5
    bsdf.inputs['Coat Roughness'].default_value = 0.02
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = -0.003

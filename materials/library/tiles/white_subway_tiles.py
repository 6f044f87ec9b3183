# matfarm: dialect=named blender=5.0
# family: tiles
# name: White Subway Tiles
# tags: tiles, subway, white, glossy, ceramic, grout, bathroom, kitchen, wall
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    tiles = nodes.new('ShaderNodeTexBrick')
    glaze = nodes.new('ShaderNodeTexNoise')
    glaze_ramp = nodes.new('ShaderNodeValToRGB')
    rough = nodes.new('ShaderNodeMapRange')
    wave = nodes.new('ShaderNodeTexNoise')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'
    tiles.offset = 0.5
    tiles.offset_frequency = 2

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], tiles.inputs['Vector'])
    links.new(mapping.outputs['Vector'], glaze.inputs['Vector'])
    links.new(mapping.outputs['Vector'], wave.inputs['Vector'])
    links.new(glaze.outputs['Fac'], glaze_ramp.inputs['Fac'])
    links.new(glaze_ramp.outputs['Color'], tiles.inputs['Color1'])
    links.new(tiles.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(tiles.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(tiles.outputs['Fac'], face.inputs['Value_001'])
    links.new(wave.outputs['Fac'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    # the pattern in 25x coordinates (the same tiles): a mortar of 0.1 keeps its lines when
    # augmentation takes its smallest step (0.05) off it; 0.004 did not
    tiles.inputs['Scale'].default_value = 25.0
    tiles.inputs['Brick Width'].default_value = 3.825
    tiles.inputs['Row Height'].default_value = 1.95
    tiles.inputs['Mortar Size'].default_value = 0.1
    tiles.inputs['Mortar Smooth'].default_value = 0.6
    tiles.inputs['Bias'].default_value = -0.4
    tiles.inputs['Color2'].default_value = [0.74, 0.74, 0.71, 1.0]
    tiles.inputs['Mortar'].default_value = [0.32, 0.32, 0.31, 1.0]
    glaze.inputs['Scale'].default_value = 6.0
    glaze.inputs['Detail'].default_value = 3.0
    glaze_ramp.color_ramp.elements[0].color = [0.78, 0.78, 0.76, 1.0]
    glaze_ramp.color_ramp.elements[1].color = [0.86, 0.86, 0.84, 1.0]
    rough.inputs['To Min'].default_value = 0.06
    rough.inputs['To Max'].default_value = 0.85
    wave.inputs['Scale'].default_value = 3.0
    wave.inputs['Detail'].default_value = 2.0
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.04
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.3
    bsdf.inputs['Coat Roughness'].default_value = 0.03
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.004

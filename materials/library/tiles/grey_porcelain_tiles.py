# matfarm: dialect=named blender=5.0
# family: tiles
# name: Grey Porcelain Floor Tiles
# tags: tiles, square, grey, large format, porcelain, matte, stone look, floor, thin grout
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    tiles = nodes.new('ShaderNodeTexBrick')
    tile_shift = nodes.new('ShaderNodeMix')
    cement = nodes.new('ShaderNodeTexNoise')
    cement_ramp = nodes.new('ShaderNodeValToRGB')
    speck = nodes.new('ShaderNodeTexVoronoi')
    speck_ramp = nodes.new('ShaderNodeValToRGB')
    speck_mix = nodes.new('ShaderNodeMix')
    grout_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    tiles.offset = 0.0
    tiles.offset_frequency = 1
    tile_shift.data_type = 'VECTOR'
    speck_mix.data_type = 'RGBA'
    speck_mix.blend_type = 'MULTIPLY'
    grout_mix.data_type = 'RGBA'
    speck.feature = 'F1'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], tiles.inputs['Vector'])
    links.new(mapping.outputs['Vector'], tile_shift.inputs['A'])
    links.new(tiles.outputs['Color'], tile_shift.inputs['B'])
    links.new(tile_shift.outputs['Result'], cement.inputs['Vector'])
    links.new(cement.outputs['Fac'], cement_ramp.inputs['Fac'])
    links.new(mapping.outputs['Vector'], speck.inputs['Vector'])
    links.new(speck.outputs['Distance'], speck_ramp.inputs['Fac'])
    links.new(cement_ramp.outputs['Color'], speck_mix.inputs['A'])
    links.new(speck_ramp.outputs['Color'], speck_mix.inputs['B'])
    links.new(tiles.outputs['Fac'], grout_mix.inputs['Factor'])
    links.new(speck_mix.outputs['Result'], grout_mix.inputs['A'])
    links.new(grout_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(cement.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(tiles.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    tiles.inputs['Scale'].default_value = 1.0
    tiles.inputs['Brick Width'].default_value = 0.45
    tiles.inputs['Row Height'].default_value = 0.45
    tiles.inputs['Mortar Size'].default_value = 0.004
    tiles.inputs['Mortar Smooth'].default_value = 0.2
    tiles.inputs['Color1'].default_value = [1.0, 0.4, 0.0, 1.0]
    tiles.inputs['Color2'].default_value = [0.0, 0.8, 0.0, 1.0]
    tiles.inputs['Mortar'].default_value = [0.0, 0.0, 0.0, 1.0]
    tile_shift.inputs['Factor'].default_value = 1.0
    cement.inputs['Scale'].default_value = 7.0
    cement.inputs['Detail'].default_value = 10.0
    cement.inputs['Roughness'].default_value = 0.6
    cement_ramp.color_ramp.elements[0].position = 0.3
    cement_ramp.color_ramp.elements[0].color = [0.1, 0.1, 0.1, 1.0]
    cement_ramp.color_ramp.elements[1].position = 0.7
    cement_ramp.color_ramp.elements[1].color = [0.2, 0.2, 0.195, 1.0]
    speck.inputs['Scale'].default_value = 180.0
    speck_ramp.color_ramp.elements[0].position = 0.0
    speck_ramp.color_ramp.elements[0].color = [0.55, 0.55, 0.55, 1.0]
    speck_ramp.color_ramp.elements[1].position = 0.4
    speck_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    speck_mix.inputs['Factor'].default_value = 1.0
    grout_mix.inputs['B'].default_value = [0.1, 0.1, 0.1, 1.0]
    rough.inputs['To Min'].default_value = 0.55
    rough.inputs['To Max'].default_value = 0.7
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = -0.002

# matfarm: dialect=named blender=5.0
# family: tiles
# name: Checkered Marble Floor
# tags: tiles, marble, checker, black and white, floor, polished, grout
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    grout = nodes.new('ShaderNodeTexBrick')
    checker = nodes.new('ShaderNodeTexChecker')
    veins = nodes.new('ShaderNodeTexNoise')
    vein_ramp = nodes.new('ShaderNodeValToRGB')
    white_stone = nodes.new('ShaderNodeMix')
    black_stone = nodes.new('ShaderNodeMix')
    pick = nodes.new('ShaderNodeMix')
    grout_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    face = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    white_stone.data_type = 'RGBA'
    black_stone.data_type = 'RGBA'
    pick.data_type = 'RGBA'
    grout_mix.data_type = 'RGBA'
    face.operation = 'SUBTRACT'
    grout.offset = 0.0
    grout.offset_frequency = 2

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], grout.inputs['Vector'])
    links.new(mapping.outputs['Vector'], checker.inputs['Vector'])
    links.new(mapping.outputs['Vector'], veins.inputs['Vector'])
    links.new(veins.outputs['Fac'], vein_ramp.inputs['Fac'])
    links.new(vein_ramp.outputs['Color'], white_stone.inputs['Factor'])
    links.new(vein_ramp.outputs['Color'], black_stone.inputs['Factor'])
    links.new(checker.outputs['Fac'], pick.inputs['Factor'])
    links.new(black_stone.outputs['Result'], pick.inputs['A'])
    links.new(white_stone.outputs['Result'], pick.inputs['B'])
    links.new(grout.outputs['Fac'], grout_mix.inputs['Factor'])
    links.new(pick.outputs['Result'], grout_mix.inputs['A'])
    links.new(grout_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(grout.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(grout.outputs['Fac'], face.inputs['Value_001'])
    links.new(face.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grout.inputs['Scale'].default_value = 1.0
    grout.inputs['Brick Width'].default_value = 0.4
    grout.inputs['Row Height'].default_value = 0.4
    grout.inputs['Mortar Size'].default_value = 0.006
    grout.inputs['Mortar Smooth'].default_value = 0.2
    checker.inputs['Scale'].default_value = 2.5
    veins.inputs['Scale'].default_value = 1.6
    veins.inputs['Detail'].default_value = 7.0
    veins.inputs['Roughness'].default_value = 0.55
    veins.inputs['Distortion'].default_value = 0.25
    vein_ramp.color_ramp.elements[0].position = 0.485
    vein_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    vein_ramp.color_ramp.elements[1].position = 0.515
    vein_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    stop = vein_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.85, 0.85, 0.85, 1.0]
    white_stone.inputs['A'].default_value = [0.8, 0.79, 0.76, 1.0]
    white_stone.inputs['B'].default_value = [0.22, 0.22, 0.24, 1.0]
    black_stone.inputs['A'].default_value = [0.018, 0.018, 0.02, 1.0]
    black_stone.inputs['B'].default_value = [0.5, 0.5, 0.5, 1.0]
    grout_mix.inputs['B'].default_value = [0.45, 0.44, 0.42, 1.0]
    rough.inputs['To Min'].default_value = 0.08
    rough.inputs['To Max'].default_value = 0.8
    face.inputs['Value'].default_value = 1.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.003

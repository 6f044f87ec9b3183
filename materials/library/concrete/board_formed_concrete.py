# matfarm: dialect=named blender=5.0
# family: concrete
# name: Board-Formed Concrete
# tags: concrete, board formed, formwork, wood grain imprint, brutalist, grey, wall
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    boards = nodes.new('ShaderNodeTexBrick')
    scatter = nodes.new('ShaderNodeVectorMath')
    stretch = nodes.new('ShaderNodeMapping')
    imprint = nodes.new('ShaderNodeTexWave')
    mottle = nodes.new('ShaderNodeTexNoise')
    mottle_ramp = nodes.new('ShaderNodeValToRGB')
    board_ramp = nodes.new('ShaderNodeValToRGB')
    board_mix = nodes.new('ShaderNodeMix')
    seam_mix = nodes.new('ShaderNodeMix')
    relief = nodes.new('ShaderNodeMath')
    seam = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    scatter.operation = 'MULTIPLY_ADD'
    board_mix.data_type = 'RGBA'
    board_mix.blend_type = 'MULTIPLY'
    seam_mix.data_type = 'RGBA'
    seam_mix.blend_type = 'MULTIPLY'
    relief.operation = 'MULTIPLY_ADD'
    seam.operation = 'SUBTRACT'
    imprint.wave_type = 'BANDS'
    imprint.bands_direction = 'Y'
    imprint.wave_profile = 'SAW'
    boards.offset = 0.5
    boards.offset_frequency = 2

    links.new(coords.outputs['Object'], boards.inputs['Vector'])
    links.new(boards.outputs['Color'], scatter.inputs['Vector'])
    links.new(coords.outputs['Object'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], imprint.inputs['Vector'])
    links.new(coords.outputs['Object'], mottle.inputs['Vector'])
    links.new(mottle.outputs['Fac'], mottle_ramp.inputs['Fac'])
    links.new(boards.outputs['Color'], board_ramp.inputs['Fac'])
    links.new(mottle_ramp.outputs['Color'], board_mix.inputs['A'])
    links.new(board_ramp.outputs['Color'], board_mix.inputs['B'])
    links.new(boards.outputs['Fac'], seam_mix.inputs['Factor'])
    links.new(board_mix.outputs['Result'], seam_mix.inputs['A'])
    links.new(seam_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(boards.outputs['Fac'], seam.inputs['Value_001'])
    links.new(imprint.outputs['Fac'], relief.inputs['Value'])
    links.new(seam.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    boards.inputs['Scale'].default_value = 1.0
    boards.inputs['Brick Width'].default_value = 2.4
    boards.inputs['Row Height'].default_value = 0.14
    boards.inputs['Mortar Size'].default_value = 0.004
    boards.inputs['Mortar Smooth'].default_value = 0.5
    boards.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    boards.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    boards.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    scatter.inputs['Vector_001'].default_value = [2.0, 5.0, 0.0]
    stretch.inputs['Scale'].default_value = [0.1, 1.0, 1.0]
    imprint.inputs['Scale'].default_value = 8.0
    imprint.inputs['Distortion'].default_value = 9.0
    imprint.inputs['Detail'].default_value = 5.0
    imprint.inputs['Detail Scale'].default_value = 1.5
    mottle.inputs['Scale'].default_value = 18.0
    mottle.inputs['Detail'].default_value = 10.0
    mottle_ramp.color_ramp.elements[0].position = 0.3
    mottle_ramp.color_ramp.elements[0].color = [0.17, 0.17, 0.165, 1.0]
    mottle_ramp.color_ramp.elements[1].position = 0.7
    mottle_ramp.color_ramp.elements[1].color = [0.32, 0.315, 0.3, 1.0]
    board_ramp.color_ramp.elements[0].color = [0.78, 0.78, 0.78, 1.0]
    board_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    board_mix.inputs['Factor'].default_value = 1.0
    seam_mix.inputs['B'].default_value = [0.5, 0.5, 0.5, 1.0]
    seam.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.4
    bsdf.inputs['Roughness'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.01

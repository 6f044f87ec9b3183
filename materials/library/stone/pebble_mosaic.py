# matfarm: dialect=named blender=5.0
# family: stone
# name: Pebble Mosaic
# tags: stone, pebbles, mosaic, river stones, rounded, grey, white, black, mortar, floor, path
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    squash = nodes.new('ShaderNodeMapping')
    edges = nodes.new('ShaderNodeTexVoronoi')
    cells = nodes.new('ShaderNodeTexVoronoi')
    dome = nodes.new('ShaderNodeMapRange')
    round_top = nodes.new('ShaderNodeMath')
    palette = nodes.new('ShaderNodeValToRGB')
    grain = nodes.new('ShaderNodeTexNoise')
    grain_mix = nodes.new('ShaderNodeMix')
    mortar_mask = nodes.new('ShaderNodeMapRange')
    mortar_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    edges.feature = 'DISTANCE_TO_EDGE'
    cells.feature = 'F1'
    round_top.operation = 'SQRT'
    grain_mix.data_type = 'RGBA'
    grain_mix.blend_type = 'OVERLAY'
    mortar_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], squash.inputs['Vector'])
    links.new(squash.outputs['Vector'], edges.inputs['Vector'])
    links.new(squash.outputs['Vector'], cells.inputs['Vector'])
    links.new(edges.outputs['Distance'], dome.inputs['Value'])
    links.new(dome.outputs['Result'], round_top.inputs['Value'])
    links.new(cells.outputs['Color'], palette.inputs['Fac'])
    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(palette.outputs['Color'], grain_mix.inputs['A'])
    links.new(grain.outputs['Color'], grain_mix.inputs['B'])
    links.new(edges.outputs['Distance'], mortar_mask.inputs['Value'])
    links.new(mortar_mask.outputs['Result'], mortar_mix.inputs['Factor'])
    links.new(grain_mix.outputs['Result'], mortar_mix.inputs['A'])
    links.new(mortar_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(mortar_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(round_top.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    squash.inputs['Rotation'].default_value = [0.0, 0.0, 0.5]
    squash.inputs['Scale'].default_value = [22.0, 36.0, 1.0]
    edges.inputs['Scale'].default_value = 1.0
    edges.inputs['Randomness'].default_value = 0.9
    cells.inputs['Scale'].default_value = 1.0
    cells.inputs['Randomness'].default_value = 0.9
    dome.inputs['From Min'].default_value = 0.04
    dome.inputs['From Max'].default_value = 0.3
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.05, 0.05, 0.05, 1.0]
    palette.color_ramp.elements[1].position = 1.0
    palette.color_ramp.elements[1].color = [0.6, 0.58, 0.54, 1.0]
    stop = palette.color_ramp.elements.new(0.3)
    stop.color = [0.2, 0.19, 0.18, 1.0]
    stop = palette.color_ramp.elements.new(0.55)
    stop.color = [0.3, 0.22, 0.15, 1.0]
    stop = palette.color_ramp.elements.new(0.75)
    stop.color = [0.42, 0.42, 0.41, 1.0]
    grain.inputs['Scale'].default_value = 80.0
    grain.inputs['Detail'].default_value = 3.0
    grain_mix.inputs['Factor'].default_value = 0.25
    mortar_mask.inputs['From Min'].default_value = 0.07
    mortar_mask.inputs['From Max'].default_value = 0.04
    mortar_mix.inputs['B'].default_value = [0.26, 0.24, 0.21, 1.0]
    rough.inputs['To Min'].default_value = 0.35
    rough.inputs['To Max'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.9
    bump.inputs['Distance'].default_value = 0.012

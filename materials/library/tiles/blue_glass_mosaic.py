# matfarm: dialect=named blender=5.0
# family: tiles
# name: Blue Glass Mosaic
# tags: tiles, mosaic, blue, glass, pool, small, square, glossy
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    tiles = nodes.new('ShaderNodeTexBrick')
    palette = nodes.new('ShaderNodeValToRGB')
    grout_mix = nodes.new('ShaderNodeMix')
    shimmer = nodes.new('ShaderNodeTexNoise')
    shimmer_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    face = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    grout_mix.data_type = 'RGBA'
    shimmer_mix.data_type = 'RGBA'
    shimmer_mix.blend_type = 'OVERLAY'
    face.operation = 'SUBTRACT'
    tiles.offset = 0.0
    tiles.offset_frequency = 2
    palette.color_ramp.interpolation = 'CONSTANT'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], tiles.inputs['Vector'])
    links.new(mapping.outputs['Vector'], shimmer.inputs['Vector'])
    links.new(tiles.outputs['Color'], palette.inputs['Fac'])
    links.new(palette.outputs['Color'], shimmer_mix.inputs['A'])
    links.new(shimmer.outputs['Color'], shimmer_mix.inputs['B'])
    links.new(tiles.outputs['Fac'], grout_mix.inputs['Factor'])
    links.new(shimmer_mix.outputs['Result'], grout_mix.inputs['A'])
    links.new(grout_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(tiles.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(tiles.outputs['Fac'], face.inputs['Value_001'])
    links.new(face.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    tiles.inputs['Scale'].default_value = 1.0
    tiles.inputs['Brick Width'].default_value = 0.025
    tiles.inputs['Row Height'].default_value = 0.025
    tiles.inputs['Mortar Size'].default_value = 0.002
    tiles.inputs['Mortar Smooth'].default_value = 0.3
    tiles.inputs['Bias'].default_value = 0.0
    tiles.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    tiles.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    tiles.inputs['Mortar'].default_value = [0.0, 0.0, 0.0, 1.0]
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.01, 0.09, 0.3, 1.0]
    palette.color_ramp.elements[1].position = 0.3
    palette.color_ramp.elements[1].color = [0.02, 0.2, 0.5, 1.0]
    stop = palette.color_ramp.elements.new(0.55)
    stop.color = [0.08, 0.38, 0.62, 1.0]
    stop = palette.color_ramp.elements.new(0.8)
    stop.color = [0.25, 0.6, 0.75, 1.0]
    grout_mix.inputs['B'].default_value = [0.62, 0.62, 0.6, 1.0]
    shimmer.inputs['Scale'].default_value = 40.0
    shimmer.inputs['Detail'].default_value = 2.0
    shimmer_mix.inputs['Factor'].default_value = 0.15
    rough.inputs['To Min'].default_value = 0.05
    rough.inputs['To Max'].default_value = 0.9
    face.inputs['Value'].default_value = 1.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.6
    bsdf.inputs['IOR'].default_value = 1.52
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.003

# matfarm: dialect=named blender=5.0
# family: tiles
# name: Navy Blue Subway Tiles
# tags: tiles, subway, navy, dark blue, glossy, ceramic, white grout, bathroom, wall
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    tiles = nodes.new('ShaderNodeTexBrick')
    shade_ramp = nodes.new('ShaderNodeValToRGB')
    pooling = nodes.new('ShaderNodeTexNoise')
    pool_mix = nodes.new('ShaderNodeMix')
    grout_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    wobble = nodes.new('ShaderNodeTexNoise')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    tiles.offset = 0.5
    tiles.offset_frequency = 2
    pool_mix.data_type = 'RGBA'
    pool_mix.blend_type = 'OVERLAY'
    grout_mix.data_type = 'RGBA'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], tiles.inputs['Vector'])
    links.new(tiles.outputs['Color'], shade_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], pooling.inputs['Vector'])
    links.new(shade_ramp.outputs['Color'], pool_mix.inputs['A'])
    links.new(pooling.outputs['Color'], pool_mix.inputs['B'])
    links.new(tiles.outputs['Fac'], grout_mix.inputs['Factor'])
    links.new(pool_mix.outputs['Result'], grout_mix.inputs['A'])
    links.new(grout_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(tiles.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(coords.outputs['Object'], wobble.inputs['Vector'])
    links.new(wobble.outputs['Fac'], relief.inputs['Value'])
    links.new(tiles.outputs['Fac'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    tiles.inputs['Scale'].default_value = 1.0
    tiles.inputs['Brick Width'].default_value = 0.2
    tiles.inputs['Row Height'].default_value = 0.1
    tiles.inputs['Mortar Size'].default_value = 0.004
    tiles.inputs['Mortar Smooth'].default_value = 0.7
    tiles.inputs['Bias'].default_value = 0.0
    tiles.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    tiles.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    tiles.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    shade_ramp.color_ramp.elements[0].position = 0.0
    shade_ramp.color_ramp.elements[0].color = [0.006, 0.012, 0.05, 1.0]
    shade_ramp.color_ramp.elements[1].position = 1.0
    shade_ramp.color_ramp.elements[1].color = [0.016, 0.03, 0.1, 1.0]
    pooling.inputs['Scale'].default_value = 10.0
    pooling.inputs['Detail'].default_value = 3.0
    pool_mix.inputs['Factor'].default_value = 0.3
    grout_mix.inputs['B'].default_value = [0.6, 0.6, 0.58, 1.0]
    rough.inputs['To Min'].default_value = 0.05
    rough.inputs['To Max'].default_value = 0.85
    wobble.inputs['Scale'].default_value = 12.0
    wobble.inputs['Detail'].default_value = 2.0
    relief.inputs['Value_001'].default_value = -0.06
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.4
    bsdf.inputs['Coat Roughness'].default_value = 0.03
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = -0.004

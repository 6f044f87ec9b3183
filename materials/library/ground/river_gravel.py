# matfarm: dialect=named blender=5.0
# family: ground
# name: River Gravel
# tags: ground, gravel, pebbles, river stones, rounded, grey, brown, path
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    stones = nodes.new('ShaderNodeTexVoronoi')
    cells = nodes.new('ShaderNodeTexVoronoi')
    dome = nodes.new('ShaderNodeMath')
    palette = nodes.new('ShaderNodeValToRGB')
    speckle = nodes.new('ShaderNodeTexNoise')
    speckle_mix = nodes.new('ShaderNodeMix')
    gap_ramp = nodes.new('ShaderNodeValToRGB')
    gap_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'VECTOR'
    stones.feature = 'DISTANCE_TO_EDGE'
    dome.operation = 'POWER'
    speckle_mix.data_type = 'RGBA'
    speckle_mix.blend_type = 'OVERLAY'
    gap_mix.data_type = 'RGBA'
    gap_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], warp.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(warp.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], stones.inputs['Vector'])
    links.new(warp_mix.outputs['Result'], cells.inputs['Vector'])
    links.new(coords.outputs['Object'], speckle.inputs['Vector'])
    links.new(stones.outputs['Distance'], dome.inputs['Value'])
    links.new(cells.outputs['Color'], palette.inputs['Fac'])
    links.new(palette.outputs['Color'], speckle_mix.inputs['A'])
    links.new(speckle.outputs['Color'], speckle_mix.inputs['B'])
    links.new(dome.outputs['Value'], gap_ramp.inputs['Fac'])
    links.new(speckle_mix.outputs['Result'], gap_mix.inputs['A'])
    links.new(gap_ramp.outputs['Color'], gap_mix.inputs['B'])
    links.new(gap_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(dome.outputs['Value'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(dome.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp.inputs['Scale'].default_value = 12.0
    warp.inputs['Detail'].default_value = 2.0
    warp_mix.inputs['Factor'].default_value = 0.02
    stones.inputs['Scale'].default_value = 28.0
    stones.inputs['Randomness'].default_value = 1.0
    cells.inputs['Scale'].default_value = 28.0
    cells.inputs['Randomness'].default_value = 1.0
    dome.inputs['Value_001'].default_value = 0.35
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.08, 0.075, 0.07, 1.0]
    palette.color_ramp.elements[1].position = 1.0
    palette.color_ramp.elements[1].color = [0.4, 0.38, 0.35, 1.0]
    stop = palette.color_ramp.elements.new(0.3)
    stop.color = [0.22, 0.16, 0.11, 1.0]
    stop = palette.color_ramp.elements.new(0.6)
    stop.color = [0.18, 0.18, 0.19, 1.0]
    stop = palette.color_ramp.elements.new(0.8)
    stop.color = [0.35, 0.27, 0.2, 1.0]
    speckle.inputs['Scale'].default_value = 150.0
    speckle.inputs['Detail'].default_value = 3.0
    speckle_mix.inputs['Factor'].default_value = 0.3
    gap_ramp.color_ramp.elements[0].position = 0.0
    gap_ramp.color_ramp.elements[0].color = [0.02, 0.02, 0.02, 1.0]
    gap_ramp.color_ramp.elements[1].position = 0.45
    gap_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    gap_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.9
    rough.inputs['To Max'].default_value = 0.55
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.015

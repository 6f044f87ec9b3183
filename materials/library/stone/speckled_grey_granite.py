# matfarm: dialect=named blender=5.0
# family: stone
# name: Speckled Grey Granite
# tags: stone, granite, grey, speckled, crystals, polished, countertop, igneous
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    crystals = nodes.new('ShaderNodeTexVoronoi')
    mineral = nodes.new('ShaderNodeValToRGB')
    grains = nodes.new('ShaderNodeTexVoronoi')
    grain_ramp = nodes.new('ShaderNodeValToRGB')
    grain_mix = nodes.new('ShaderNodeMix')
    cloud = nodes.new('ShaderNodeTexNoise')
    cloud_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'VECTOR'
    grain_mix.data_type = 'RGBA'
    cloud_mix.data_type = 'RGBA'
    cloud_mix.blend_type = 'MULTIPLY'
    mineral.color_ramp.interpolation = 'CONSTANT'
    grain_ramp.color_ramp.interpolation = 'CONSTANT'

    links.new(coords.outputs['Object'], warp.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(warp.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], crystals.inputs['Vector'])
    links.new(warp_mix.outputs['Result'], grains.inputs['Vector'])
    links.new(coords.outputs['Object'], cloud.inputs['Vector'])
    links.new(crystals.outputs['Color'], mineral.inputs['Fac'])
    links.new(grains.outputs['Color'], grain_ramp.inputs['Fac'])
    links.new(grain_ramp.outputs['Alpha'], grain_mix.inputs['Factor'])
    links.new(mineral.outputs['Color'], grain_mix.inputs['A'])
    links.new(grain_ramp.outputs['Color'], grain_mix.inputs['B'])
    links.new(grain_mix.outputs['Result'], cloud_mix.inputs['A'])
    links.new(cloud.outputs['Color'], cloud_mix.inputs['B'])
    links.new(cloud_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(crystals.outputs['Distance'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(crystals.outputs['Distance'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp.inputs['Scale'].default_value = 30.0
    warp.inputs['Detail'].default_value = 2.0
    warp_mix.inputs['Factor'].default_value = 0.008
    crystals.inputs['Scale'].default_value = 70.0
    crystals.inputs['Randomness'].default_value = 1.0
    mineral.color_ramp.elements[0].position = 0.0
    mineral.color_ramp.elements[0].color = [0.03, 0.03, 0.032, 1.0]
    mineral.color_ramp.elements[1].position = 0.3
    mineral.color_ramp.elements[1].color = [0.16, 0.16, 0.165, 1.0]
    stop = mineral.color_ramp.elements.new(0.55)
    stop.color = [0.42, 0.41, 0.4, 1.0]
    stop = mineral.color_ramp.elements.new(0.85)
    stop.color = [0.3, 0.25, 0.23, 1.0]
    grains.inputs['Scale'].default_value = 150.0
    grain_ramp.color_ramp.elements[0].position = 0.0
    grain_ramp.color_ramp.elements[0].color = [0.01, 0.01, 0.012, 1.0]
    grain_ramp.color_ramp.elements[0].alpha = 1.0
    grain_ramp.color_ramp.elements[1].position = 0.25
    grain_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    grain_ramp.color_ramp.elements[1].alpha = 0.0
    cloud.inputs['Scale'].default_value = 3.0
    cloud.inputs['Detail'].default_value = 4.0
    cloud_mix.inputs['Factor'].default_value = 0.2
    rough.inputs['To Min'].default_value = 0.25
    rough.inputs['To Max'].default_value = 0.4
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.1
    bump.inputs['Distance'].default_value = 0.001

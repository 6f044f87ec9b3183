# matfarm: dialect=named blender=5.0
# family: stone
# name: Salt and Pepper Granite
# tags: stone, granite, white, light grey, black speckles, salt and pepper, polished, countertop
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    jitter = nodes.new('ShaderNodeTexNoise')
    warp = nodes.new('ShaderNodeMix')
    crystals = nodes.new('ShaderNodeTexVoronoi')
    mineral = nodes.new('ShaderNodeValToRGB')
    small = nodes.new('ShaderNodeTexVoronoi')
    small_ramp = nodes.new('ShaderNodeValToRGB')
    dots = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp.data_type = 'VECTOR'
    crystals.feature = 'F1'
    small.feature = 'F1'
    mineral.color_ramp.interpolation = 'CONSTANT'
    small_ramp.color_ramp.interpolation = 'CONSTANT'
    dots.data_type = 'RGBA'
    dots.blend_type = 'DARKEN'

    links.new(coords.outputs['Object'], jitter.inputs['Vector'])
    links.new(coords.outputs['Object'], warp.inputs['A'])
    links.new(jitter.outputs['Color'], warp.inputs['B'])
    links.new(warp.outputs['Result'], crystals.inputs['Vector'])
    links.new(crystals.outputs['Color'], mineral.inputs['Fac'])
    links.new(coords.outputs['Object'], small.inputs['Vector'])
    links.new(small.outputs['Color'], small_ramp.inputs['Fac'])
    links.new(mineral.outputs['Color'], dots.inputs['A'])
    links.new(small_ramp.outputs['Color'], dots.inputs['B'])
    links.new(dots.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(crystals.outputs['Distance'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(crystals.outputs['Distance'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    jitter.inputs['Scale'].default_value = 30.0
    jitter.inputs['Detail'].default_value = 2.0
    warp.inputs['Factor'].default_value = 0.01
    crystals.inputs['Scale'].default_value = 110.0
    mineral.color_ramp.elements[0].position = 0.0
    mineral.color_ramp.elements[0].color = [0.03, 0.03, 0.032, 1.0]
    mineral.color_ramp.elements[1].position = 0.6
    mineral.color_ramp.elements[1].color = [0.62, 0.62, 0.6, 1.0]
    stop = mineral.color_ramp.elements.new(0.2)
    stop.color = [0.3, 0.3, 0.31, 1.0]
    stop = mineral.color_ramp.elements.new(0.4)
    stop.color = [0.5, 0.5, 0.5, 1.0]
    stop = mineral.color_ramp.elements.new(0.85)
    stop.color = [0.7, 0.69, 0.67, 1.0]
    small.inputs['Scale'].default_value = 260.0
    small_ramp.color_ramp.elements[0].position = 0.0
    small_ramp.color_ramp.elements[0].color = [0.02, 0.02, 0.02, 1.0]
    small_ramp.color_ramp.elements[1].position = 0.15
    small_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    dots.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.12
    rough.inputs['To Max'].default_value = 0.2
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.05
    bump.inputs['Distance'].default_value = 0.001

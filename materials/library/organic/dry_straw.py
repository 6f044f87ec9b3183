# matfarm: dialect=named blender=5.0
# family: organic
# name: Dry Straw
# tags: organic, straw, hay, dried grass, golden, yellow, strands, thatch
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    layer_map_a = nodes.new('ShaderNodeMapping')
    layer_a = nodes.new('ShaderNodeTexNoise')
    layer_map_b = nodes.new('ShaderNodeMapping')
    layer_b = nodes.new('ShaderNodeTexNoise')
    top = nodes.new('ShaderNodeMath')
    stalk = nodes.new('ShaderNodeMapRange')
    straw_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    top.operation = 'MAXIMUM'

    links.new(coords.outputs['Object'], layer_map_a.inputs['Vector'])
    links.new(layer_map_a.outputs['Vector'], layer_a.inputs['Vector'])
    links.new(coords.outputs['Object'], layer_map_b.inputs['Vector'])
    links.new(layer_map_b.outputs['Vector'], layer_b.inputs['Vector'])
    links.new(layer_a.outputs['Fac'], top.inputs['Value'])
    links.new(layer_b.outputs['Fac'], top.inputs['Value_001'])
    links.new(top.outputs['Value'], stalk.inputs['Value'])
    links.new(stalk.outputs['Result'], straw_ramp.inputs['Fac'])
    links.new(stalk.outputs['Result'], bump.inputs['Height'])
    links.new(straw_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    layer_map_a.inputs['Rotation'].default_value = [0.0, 0.0, 0.25]
    layer_map_a.inputs['Scale'].default_value = [1.2, 90.0, 1.0]
    layer_a.inputs['Scale'].default_value = 2.0
    layer_a.inputs['Detail'].default_value = 4.0
    layer_a.inputs['Roughness'].default_value = 0.5
    layer_map_b.inputs['Rotation'].default_value = [0.0, 0.0, -0.35]
    layer_map_b.inputs['Scale'].default_value = [1.2, 70.0, 1.0]
    layer_b.inputs['Scale'].default_value = 2.0
    layer_b.inputs['Detail'].default_value = 4.0
    layer_b.inputs['Roughness'].default_value = 0.5
    stalk.inputs['From Min'].default_value = 0.45
    stalk.inputs['From Max'].default_value = 0.75
    stalk.inputs['To Min'].default_value = 0.0
    stalk.inputs['To Max'].default_value = 1.0
    straw_ramp.color_ramp.elements[0].position = 0.0
    straw_ramp.color_ramp.elements[0].color = [0.048, 0.027, 0.006, 1.0]
    straw_ramp.color_ramp.elements[1].position = 0.4
    straw_ramp.color_ramp.elements[1].color = [0.332, 0.195, 0.032, 1.0]
    stop = straw_ramp.color_ramp.elements.new(0.8)
    stop.color = [0.672, 0.456, 0.122, 1.0]
    stop = straw_ramp.color_ramp.elements.new(1.0)
    stop.color = [0.791, 0.597, 0.216, 1.0]
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.006
    bsdf.inputs['Roughness'].default_value = 0.6
    bsdf.inputs['Specular IOR Level'].default_value = 0.4

# matfarm: dialect=named blender=5.0
# family: concrete
# name: Dark Grey Multicolour Fleck Paint
# tags: paint, speckled, flecked, dark grey, multicolour, fleck, zolatone, satin
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    flecks = nodes.new('ShaderNodeTexVoronoi')
    fleck_colour = nodes.new('ShaderNodeValToRGB')
    dot = nodes.new('ShaderNodeMapRange')
    ground = nodes.new('ShaderNodeTexNoise')
    base_ramp = nodes.new('ShaderNodeValToRGB')
    fleck_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    fleck_colour.color_ramp.interpolation = 'CONSTANT'
    fleck_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], flecks.inputs['Vector'])
    links.new(flecks.outputs['Color'], fleck_colour.inputs['Fac'])
    links.new(flecks.outputs['Distance'], dot.inputs['Value'])
    links.new(coords.outputs['Object'], ground.inputs['Vector'])
    links.new(ground.outputs['Fac'], base_ramp.inputs['Fac'])
    links.new(dot.outputs['Result'], fleck_mix.inputs['Factor'])
    links.new(base_ramp.outputs['Color'], fleck_mix.inputs['A'])
    links.new(fleck_colour.outputs['Color'], fleck_mix.inputs['B'])
    links.new(dot.outputs['Result'], bump.inputs['Height'])
    links.new(fleck_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    flecks.inputs['Scale'].default_value = 110.0
    flecks.inputs['Randomness'].default_value = 1.0
    fleck_colour.color_ramp.elements[0].position = 0.0
    fleck_colour.color_ramp.elements[0].color = [0.578, 0.565, 0.527, 1.0]
    fleck_colour.color_ramp.elements[1].position = 0.25
    fleck_colour.color_ramp.elements[1].color = [0.445, 0.042, 0.027, 1.0]
    stop = fleck_colour.color_ramp.elements.new(0.45)
    stop.color = [0.028, 0.112, 0.392, 1.0]
    stop = fleck_colour.color_ramp.elements.new(0.6)
    stop.color = [0.694, 0.445, 0.042, 1.0]
    stop = fleck_colour.color_ramp.elements.new(0.75)
    stop.color = [0.102, 0.107, 0.117, 1.0]
    dot.inputs['From Min'].default_value = 0.18
    dot.inputs['From Max'].default_value = 0.24
    dot.inputs['To Min'].default_value = 1.0
    dot.inputs['To Max'].default_value = 0.0
    ground.inputs['Scale'].default_value = 6.0
    ground.inputs['Detail'].default_value = 3.0
    ground.inputs['Roughness'].default_value = 0.5
    base_ramp.color_ramp.elements[0].position = 0.3
    base_ramp.color_ramp.elements[0].color = [0.023, 0.024, 0.026, 1.0]
    base_ramp.color_ramp.elements[1].position = 0.7
    base_ramp.color_ramp.elements[1].color = [0.033, 0.034, 0.037, 1.0]
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.001
    bsdf.inputs['Roughness'].default_value = 0.45
    bsdf.inputs['Specular IOR Level'].default_value = 0.45

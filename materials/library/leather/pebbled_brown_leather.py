# matfarm: dialect=named blender=5.0
# family: leather
# name: Pebbled Brown Leather
# tags: leather, brown, pebble grain, upholstery, sofa, bag, satin
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    pebbles = nodes.new('ShaderNodeTexVoronoi')
    creases = nodes.new('ShaderNodeTexNoise')
    crease_ramp = nodes.new('ShaderNodeValToRGB')
    height = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    cavity_ramp = nodes.new('ShaderNodeValToRGB')
    cavity_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    pebbles.feature = 'DISTANCE_TO_EDGE'
    height.operation = 'MULTIPLY'
    cavity_mix.data_type = 'RGBA'
    cavity_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], pebbles.inputs['Vector'])
    links.new(coords.outputs['Object'], creases.inputs['Vector'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(creases.outputs['Fac'], crease_ramp.inputs['Fac'])
    links.new(pebbles.outputs['Distance'], height.inputs['Value'])
    links.new(crease_ramp.outputs['Color'], height.inputs['Value_001'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(height.outputs['Value'], cavity_ramp.inputs['Fac'])
    links.new(hide_ramp.outputs['Color'], cavity_mix.inputs['A'])
    links.new(cavity_ramp.outputs['Color'], cavity_mix.inputs['B'])
    links.new(cavity_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(height.outputs['Value'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    pebbles.inputs['Scale'].default_value = 90.0
    pebbles.inputs['Randomness'].default_value = 1.0
    creases.inputs['Scale'].default_value = 6.0
    creases.inputs['Detail'].default_value = 8.0
    creases.inputs['Roughness'].default_value = 0.6
    crease_ramp.color_ramp.elements[0].position = 0.3
    crease_ramp.color_ramp.elements[0].color = [0.3, 0.3, 0.3, 1.0]
    crease_ramp.color_ramp.elements[1].position = 0.6
    crease_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tone.inputs['Scale'].default_value = 3.0
    tone.inputs['Detail'].default_value = 6.0
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.06, 0.025, 0.01, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.7
    hide_ramp.color_ramp.elements[1].color = [0.15, 0.065, 0.025, 1.0]
    cavity_ramp.color_ramp.elements[0].position = 0.0
    cavity_ramp.color_ramp.elements[0].color = [0.45, 0.4, 0.38, 1.0]
    cavity_ramp.color_ramp.elements[1].position = 0.25
    cavity_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    cavity_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['From Max'].default_value = 0.3
    rough.inputs['To Min'].default_value = 0.65
    rough.inputs['To Max'].default_value = 0.42
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Sheen Weight'].default_value = 0.1
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.004

# matfarm: dialect=named blender=5.0
# family: leather
# name: Pebbled Black Leather
# tags: leather, black, pebbled, pebble grain, handbag, wallet, satin
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    pebbles = nodes.new('ShaderNodeTexVoronoi')
    fine_pebbles = nodes.new('ShaderNodeTexVoronoi')
    dome = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    cavity_ramp = nodes.new('ShaderNodeValToRGB')
    cavity_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    pebbles.feature = 'SMOOTH_F1'
    fine_pebbles.feature = 'SMOOTH_F1'
    dome.operation = 'MINIMUM'
    height.operation = 'SUBTRACT'
    cavity_mix.data_type = 'RGBA'
    cavity_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], pebbles.inputs['Vector'])
    links.new(coords.outputs['Object'], fine_pebbles.inputs['Vector'])
    links.new(pebbles.outputs['Distance'], dome.inputs['Value'])
    links.new(fine_pebbles.outputs['Distance'], dome.inputs['Value_001'])
    links.new(dome.outputs['Value'], height.inputs['Value_001'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(height.outputs['Value'], cavity_ramp.inputs['Fac'])
    links.new(hide_ramp.outputs['Color'], cavity_mix.inputs['A'])
    links.new(cavity_ramp.outputs['Color'], cavity_mix.inputs['B'])
    links.new(height.outputs['Value'], rough.inputs['Value'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(cavity_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    pebbles.inputs['Scale'].default_value = 70.0
    pebbles.inputs['Randomness'].default_value = 1.0
    pebbles.inputs['Smoothness'].default_value = 0.3
    fine_pebbles.inputs['Scale'].default_value = 130.0
    fine_pebbles.inputs['Randomness'].default_value = 1.0
    fine_pebbles.inputs['Smoothness'].default_value = 0.3
    height.inputs['Value'].default_value = 1.0
    tone.inputs['Scale'].default_value = 3.0
    tone.inputs['Detail'].default_value = 4.0
    tone.inputs['Roughness'].default_value = 0.5
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.002, 0.002, 0.002, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.7
    hide_ramp.color_ramp.elements[1].color = [0.006, 0.006, 0.005, 1.0]
    cavity_ramp.color_ramp.elements[0].position = 0.45
    cavity_ramp.color_ramp.elements[0].color = [0.091, 0.091, 0.091, 1.0]
    cavity_ramp.color_ramp.elements[1].position = 0.8
    cavity_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    cavity_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['From Min'].default_value = 0.4
    rough.inputs['From Max'].default_value = 0.9
    rough.inputs['To Min'].default_value = 0.7
    rough.inputs['To Max'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

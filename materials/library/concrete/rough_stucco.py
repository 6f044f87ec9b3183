# matfarm: dialect=named blender=5.0
# family: concrete
# name: Rough Stucco
# tags: stucco, render, rough, cream, facade, exterior, wall, textured
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    lumps = nodes.new('ShaderNodeTexVoronoi')
    lump_shape = nodes.new('ShaderNodeMath')
    sand = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    cavity_ramp = nodes.new('ShaderNodeValToRGB')
    cavity_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    lumps.feature = 'SMOOTH_F1'
    lump_shape.operation = 'POWER'
    height.operation = 'MULTIPLY_ADD'
    cavity_mix.data_type = 'RGBA'
    cavity_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], lumps.inputs['Vector'])
    links.new(coords.outputs['Object'], sand.inputs['Vector'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(lumps.outputs['Distance'], lump_shape.inputs['Value'])
    links.new(sand.outputs['Fac'], height.inputs['Value'])
    links.new(lump_shape.outputs['Value'], height.inputs['Value_002'])
    links.new(tone.outputs['Fac'], tone_ramp.inputs['Fac'])
    links.new(height.outputs['Value'], cavity_ramp.inputs['Fac'])
    links.new(tone_ramp.outputs['Color'], cavity_mix.inputs['A'])
    links.new(cavity_ramp.outputs['Color'], cavity_mix.inputs['B'])
    links.new(cavity_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    lumps.inputs['Scale'].default_value = 30.0
    lumps.inputs['Smoothness'].default_value = 0.5
    lumps.inputs['Randomness'].default_value = 1.0
    lump_shape.inputs['Value_001'].default_value = 0.6
    sand.inputs['Scale'].default_value = 150.0
    sand.inputs['Detail'].default_value = 4.0
    height.inputs['Value_001'].default_value = 0.5
    tone.inputs['Scale'].default_value = 2.0
    tone.inputs['Detail'].default_value = 6.0
    tone_ramp.color_ramp.elements[0].position = 0.35
    tone_ramp.color_ramp.elements[0].color = [0.34, 0.27, 0.17, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.7
    tone_ramp.color_ramp.elements[1].color = [0.45, 0.37, 0.25, 1.0]
    cavity_ramp.color_ramp.elements[0].position = 0.2
    cavity_ramp.color_ramp.elements[0].color = [0.35, 0.32, 0.28, 1.0]
    cavity_ramp.color_ramp.elements[1].position = 0.7
    cavity_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    cavity_mix.inputs['Factor'].default_value = 1.0
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.02

# matfarm: dialect=named blender=5.0
# family: organic
# name: Birch Bark
# tags: organic, bark, birch, white, lenticels, peeling, tree, papery
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stretch = nodes.new('ShaderNodeMapping')
    marks = nodes.new('ShaderNodeTexNoise')
    mark_ramp = nodes.new('ShaderNodeValToRGB')
    lenticels = nodes.new('ShaderNodeTexNoise')
    lenticel_ramp = nodes.new('ShaderNodeValToRGB')
    dark = nodes.new('ShaderNodeMath')
    peel = nodes.new('ShaderNodeTexNoise')
    peel_ramp = nodes.new('ShaderNodeValToRGB')
    paper = nodes.new('ShaderNodeTexNoise')
    paper_ramp = nodes.new('ShaderNodeValToRGB')
    peel_mix = nodes.new('ShaderNodeMix')
    mark_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    dark.operation = 'MAXIMUM'
    peel_mix.data_type = 'RGBA'
    mark_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], marks.inputs['Vector'])
    links.new(stretch.outputs['Vector'], lenticels.inputs['Vector'])
    links.new(coords.outputs['Object'], peel.inputs['Vector'])
    links.new(coords.outputs['Object'], paper.inputs['Vector'])
    links.new(marks.outputs['Fac'], mark_ramp.inputs['Fac'])
    links.new(lenticels.outputs['Fac'], lenticel_ramp.inputs['Fac'])
    links.new(mark_ramp.outputs['Color'], dark.inputs['Value'])
    links.new(lenticel_ramp.outputs['Color'], dark.inputs['Value_001'])
    links.new(peel.outputs['Fac'], peel_ramp.inputs['Fac'])
    links.new(paper.outputs['Fac'], paper_ramp.inputs['Fac'])
    links.new(peel_ramp.outputs['Alpha'], peel_mix.inputs['Factor'])
    links.new(paper_ramp.outputs['Color'], peel_mix.inputs['A'])
    links.new(peel_ramp.outputs['Color'], peel_mix.inputs['B'])
    links.new(dark.outputs['Value'], mark_mix.inputs['Factor'])
    links.new(peel_mix.outputs['Result'], mark_mix.inputs['A'])
    links.new(mark_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(dark.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stretch.inputs['Scale'].default_value = [0.15, 3.0, 1.0]
    marks.inputs['Scale'].default_value = 2.0
    marks.inputs['Detail'].default_value = 6.0
    marks.inputs['Roughness'].default_value = 0.65
    mark_ramp.color_ramp.elements[0].position = 0.56
    mark_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    mark_ramp.color_ramp.elements[1].position = 0.62
    mark_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    lenticels.inputs['Scale'].default_value = 12.0
    lenticels.inputs['Detail'].default_value = 3.0
    lenticel_ramp.color_ramp.elements[0].position = 0.6
    lenticel_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    lenticel_ramp.color_ramp.elements[1].position = 0.64
    lenticel_ramp.color_ramp.elements[1].color = [0.9, 0.9, 0.9, 1.0]
    peel.inputs['Scale'].default_value = 3.0
    peel.inputs['Detail'].default_value = 8.0
    peel_ramp.color_ramp.elements[0].position = 0.58
    peel_ramp.color_ramp.elements[0].color = [0.4, 0.18, 0.08, 1.0]
    peel_ramp.color_ramp.elements[0].alpha = 0.0
    peel_ramp.color_ramp.elements[1].position = 0.62
    peel_ramp.color_ramp.elements[1].color = [0.4, 0.2, 0.1, 1.0]
    peel_ramp.color_ramp.elements[1].alpha = 1.0
    paper.inputs['Scale'].default_value = 20.0
    paper.inputs['Detail'].default_value = 6.0
    paper_ramp.color_ramp.elements[0].position = 0.3
    paper_ramp.color_ramp.elements[0].color = [0.36, 0.34, 0.3, 1.0]
    paper_ramp.color_ramp.elements[1].position = 0.7
    paper_ramp.color_ramp.elements[1].color = [0.66, 0.64, 0.6, 1.0]
    mark_mix.inputs['B'].default_value = [0.03, 0.025, 0.022, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.75
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bsdf.inputs['Sheen Weight'].default_value = 0.2
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.004

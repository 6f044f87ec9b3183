# matfarm: dialect=named blender=5.0
# family: pattern
# name: Chevron Zigzag
# tags: pattern, chevron, zigzag, herringbone stripes, stylised, mustard, grey, geometric
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grid = nodes.new('ShaderNodeMapping')
    split = nodes.new('ShaderNodeSeparateXYZ')
    tooth = nodes.new('ShaderNodeMath')
    zig = nodes.new('ShaderNodeMath')
    bands = nodes.new('ShaderNodeMath')
    palette = nodes.new('ShaderNodeValToRGB')
    paper = nodes.new('ShaderNodeTexNoise')
    paper_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    tooth.operation = 'PINGPONG'
    zig.operation = 'ADD'
    bands.operation = 'FRACT'
    palette.color_ramp.interpolation = 'CONSTANT'
    paper_mix.data_type = 'RGBA'
    paper_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], grid.inputs['Vector'])
    links.new(grid.outputs['Vector'], split.inputs['Vector'])
    links.new(split.outputs['X'], tooth.inputs['Value'])
    links.new(tooth.outputs['Value'], zig.inputs['Value'])
    links.new(split.outputs['Y'], zig.inputs['Value_001'])
    links.new(zig.outputs['Value'], bands.inputs['Value'])
    links.new(bands.outputs['Value'], palette.inputs['Fac'])
    links.new(coords.outputs['Object'], paper.inputs['Vector'])
    links.new(palette.outputs['Color'], paper_mix.inputs['A'])
    links.new(paper.outputs['Color'], paper_mix.inputs['B'])
    links.new(paper_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(paper.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grid.inputs['Scale'].default_value = [5.0, 5.0, 1.0]
    tooth.inputs['Value_001'].default_value = 0.5
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.6, 0.4, 0.04, 1.0]
    palette.color_ramp.elements[1].position = 0.66
    palette.color_ramp.elements[1].color = [0.15, 0.15, 0.16, 1.0]
    stop = palette.color_ramp.elements.new(0.33)
    stop.color = [0.75, 0.73, 0.68, 1.0]
    paper.inputs['Scale'].default_value = 60.0
    paper.inputs['Detail'].default_value = 5.0
    paper_mix.inputs['Factor'].default_value = 0.12
    bsdf.inputs['Roughness'].default_value = 0.6
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.1
    bump.inputs['Distance'].default_value = 0.001

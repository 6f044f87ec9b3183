# matfarm: dialect=named blender=5.0
# family: pattern
# name: Navy Polka Dots
# tags: pattern, polka dots, dots, navy, white, stylised, fabric print, retro
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    grid = nodes.new('ShaderNodeTexVoronoi')
    dots = nodes.new('ShaderNodeMapRange')
    print_mix = nodes.new('ShaderNodeMix')
    weave = nodes.new('ShaderNodeTexNoise')
    weave_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    grid.voronoi_dimensions = '2D'
    print_mix.data_type = 'RGBA'
    weave_mix.data_type = 'RGBA'
    weave_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], grid.inputs['Vector'])
    links.new(grid.outputs['Distance'], dots.inputs['Value'])
    links.new(dots.outputs['Result'], print_mix.inputs['Factor'])
    links.new(coords.outputs['Object'], weave.inputs['Vector'])
    links.new(print_mix.outputs['Result'], weave_mix.inputs['A'])
    links.new(weave.outputs['Color'], weave_mix.inputs['B'])
    links.new(weave_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(dots.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Rotation'].default_value = [0.0, 0.0, 0.7854]
    mapping.inputs['Scale'].default_value = [7.0, 7.0, 7.0]
    grid.inputs['Scale'].default_value = 1.0
    grid.inputs['Randomness'].default_value = 0.0
    dots.inputs['From Min'].default_value = 0.24
    dots.inputs['From Max'].default_value = 0.22
    print_mix.inputs['A'].default_value = [0.01, 0.02, 0.07, 1.0]
    print_mix.inputs['B'].default_value = [0.8, 0.78, 0.72, 1.0]
    weave.inputs['Scale'].default_value = 90.0
    weave.inputs['Detail'].default_value = 3.0
    weave_mix.inputs['Factor'].default_value = 0.1
    bsdf.inputs['Roughness'].default_value = 0.8
    bsdf.inputs['Sheen Weight'].default_value = 0.3
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.1
    bump.inputs['Distance'].default_value = 0.001

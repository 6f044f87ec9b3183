# matfarm: dialect=named blender=5.0
# family: pattern
# name: Red and Cream Checkerboard
# tags: pattern, checker, checkerboard, red, cream, stylised, painted, retro
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    checker = nodes.new('ShaderNodeTexChecker')
    wear = nodes.new('ShaderNodeTexNoise')
    wear_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    wear_mix.data_type = 'RGBA'
    wear_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], checker.inputs['Vector'])
    links.new(coords.outputs['Object'], wear.inputs['Vector'])
    links.new(checker.outputs['Color'], wear_mix.inputs['A'])
    links.new(wear.outputs['Color'], wear_mix.inputs['B'])
    links.new(wear_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(wear.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(wear.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Rotation'].default_value = [0.0, 0.0, 0.0]
    checker.inputs['Scale'].default_value = 8.0
    checker.inputs['Color1'].default_value = [0.45, 0.02, 0.02, 1.0]
    checker.inputs['Color2'].default_value = [0.75, 0.68, 0.52, 1.0]
    wear.inputs['Scale'].default_value = 60.0
    wear.inputs['Detail'].default_value = 6.0
    wear_mix.inputs['Factor'].default_value = 0.3
    rough.inputs['To Min'].default_value = 0.35
    rough.inputs['To Max'].default_value = 0.6
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.001

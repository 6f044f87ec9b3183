# matfarm: dialect=named blender=5.0
# family: concrete
# name: Sand-Finish Stucco
# tags: stucco, sand finish, render, fine, granular, off-white, facade, matte
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    sand = nodes.new('ShaderNodeTexVoronoi')
    grit = nodes.new('ShaderNodeTexNoise')
    float_marks = nodes.new('ShaderNodeTexNoise')
    grain = nodes.new('ShaderNodeMath')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    grain_ramp = nodes.new('ShaderNodeValToRGB')
    grain_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    sand.feature = 'SMOOTH_F1'
    grain.operation = 'MULTIPLY_ADD'
    grain_mix.data_type = 'RGBA'
    grain_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], sand.inputs['Vector'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(coords.outputs['Object'], float_marks.inputs['Vector'])
    links.new(grit.outputs['Fac'], grain.inputs['Value'])
    links.new(sand.outputs['Distance'], grain.inputs['Value_002'])
    links.new(float_marks.outputs['Fac'], tone_ramp.inputs['Fac'])
    links.new(grain.outputs['Value'], grain_ramp.inputs['Fac'])
    links.new(tone_ramp.outputs['Color'], grain_mix.inputs['A'])
    links.new(grain_ramp.outputs['Color'], grain_mix.inputs['B'])
    links.new(grain.outputs['Value'], bump.inputs['Height'])
    links.new(grain_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    sand.inputs['Scale'].default_value = 320.0
    sand.inputs['Randomness'].default_value = 1.0
    sand.inputs['Smoothness'].default_value = 0.2
    grit.inputs['Scale'].default_value = 500.0
    grit.inputs['Detail'].default_value = 2.0
    grit.inputs['Roughness'].default_value = 0.5
    float_marks.inputs['Scale'].default_value = 3.0
    float_marks.inputs['Detail'].default_value = 4.0
    float_marks.inputs['Roughness'].default_value = 0.5
    grain.inputs['Value_001'].default_value = 0.5
    tone_ramp.color_ramp.elements[0].position = 0.3
    tone_ramp.color_ramp.elements[0].color = [0.485, 0.429, 0.332, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.7
    tone_ramp.color_ramp.elements[1].color = [0.584, 0.527, 0.423, 1.0]
    grain_ramp.color_ramp.elements[0].position = 0.2
    grain_ramp.color_ramp.elements[0].color = [0.323, 0.323, 0.323, 1.0]
    grain_ramp.color_ramp.elements[1].position = 0.9
    grain_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    grain_mix.inputs['Factor'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3

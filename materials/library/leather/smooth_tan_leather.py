# matfarm: dialect=named blender=5.0
# family: leather
# name: Smooth Tan Leather
# tags: leather, tan, smooth, full grain, aniline, satin, saddle, bag
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grain = nodes.new('ShaderNodeTexVoronoi')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    creases = nodes.new('ShaderNodeTexNoise')
    centred = nodes.new('ShaderNodeMath')
    offset = nodes.new('ShaderNodeMath')
    fold = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    shade_ramp = nodes.new('ShaderNodeValToRGB')
    shade_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    grain.feature = 'DISTANCE_TO_EDGE'
    centred.operation = 'SUBTRACT'
    offset.operation = 'ABSOLUTE'
    height.operation = 'MULTIPLY_ADD'
    shade_mix.data_type = 'RGBA'
    shade_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], creases.inputs['Vector'])
    links.new(creases.outputs['Fac'], centred.inputs['Value'])
    links.new(centred.outputs['Value'], offset.inputs['Value'])
    links.new(offset.outputs['Value'], fold.inputs['Value'])
    links.new(fold.outputs['Result'], height.inputs['Value'])
    links.new(grain.outputs['Distance'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], shade_ramp.inputs['Fac'])
    links.new(hide_ramp.outputs['Color'], shade_mix.inputs['A'])
    links.new(shade_ramp.outputs['Color'], shade_mix.inputs['B'])
    links.new(height.outputs['Value'], rough.inputs['Value'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(shade_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grain.inputs['Scale'].default_value = 260.0
    grain.inputs['Randomness'].default_value = 1.0
    tone.inputs['Scale'].default_value = 2.5
    tone.inputs['Detail'].default_value = 5.0
    tone.inputs['Roughness'].default_value = 0.55
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.27, 0.093, 0.03, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.72
    hide_ramp.color_ramp.elements[1].color = [0.485, 0.202, 0.065, 1.0]
    creases.inputs['Scale'].default_value = 7.0
    creases.inputs['Detail'].default_value = 3.0
    creases.inputs['Roughness'].default_value = 0.5
    creases.inputs['Distortion'].default_value = 0.4
    centred.inputs['Value_001'].default_value = 0.5
    fold.inputs['From Min'].default_value = 0.0
    fold.inputs['From Max'].default_value = 0.008
    fold.inputs['To Min'].default_value = 1.0
    fold.inputs['To Max'].default_value = 0.0
    height.inputs['Value_001'].default_value = -0.4
    shade_ramp.color_ramp.elements[0].position = 0.0
    shade_ramp.color_ramp.elements[0].color = [0.552, 0.552, 0.552, 1.0]
    shade_ramp.color_ramp.elements[1].position = 0.1
    shade_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    shade_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 0.5
    rough.inputs['To Min'].default_value = 0.55
    rough.inputs['To Max'].default_value = 0.38
    bump.inputs['Strength'].default_value = 0.35
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.15
    bsdf.inputs['Coat Roughness'].default_value = 0.3

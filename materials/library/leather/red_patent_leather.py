# matfarm: dialect=named blender=5.0
# family: leather
# name: Red Patent Leather
# tags: leather, patent, red, glossy, high gloss, lacquered, shoes, vinyl
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    wobble = nodes.new('ShaderNodeTexNoise')
    crinkle = nodes.new('ShaderNodeTexNoise')
    crease = nodes.new('ShaderNodeMapRange')
    fold = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    fold.operation = 'PINGPONG'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], wobble.inputs['Vector'])
    links.new(coords.outputs['Object'], crinkle.inputs['Vector'])
    links.new(crinkle.outputs['Fac'], crease.inputs['Value'])
    links.new(crease.outputs['Result'], fold.inputs['Value'])
    links.new(fold.outputs['Value'], height.inputs['Value'])
    links.new(wobble.outputs['Fac'], height.inputs['Value_002'])
    links.new(wobble.outputs['Fac'], tone_ramp.inputs['Fac'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(tone_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    wobble.inputs['Scale'].default_value = 1.5
    wobble.inputs['Detail'].default_value = 2.0
    wobble.inputs['Roughness'].default_value = 0.5
    crinkle.inputs['Scale'].default_value = 14.0
    crinkle.inputs['Detail'].default_value = 3.0
    crinkle.inputs['Roughness'].default_value = 0.5
    crinkle.inputs['Distortion'].default_value = 0.5
    crease.inputs['From Min'].default_value = 0.47
    crease.inputs['From Max'].default_value = 0.53
    crease.inputs['To Min'].default_value = 0.0
    crease.inputs['To Max'].default_value = 1.0
    fold.inputs['Value_001'].default_value = 0.5
    height.inputs['Value_001'].default_value = 0.15
    tone_ramp.color_ramp.elements[0].position = 0.3
    tone_ramp.color_ramp.elements[0].color = [0.202, 0.002, 0.004, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.7
    tone_ramp.color_ramp.elements[1].color = [0.323, 0.004, 0.006, 1.0]
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.01
    bsdf.inputs['Roughness'].default_value = 0.08
    bsdf.inputs['Specular IOR Level'].default_value = 0.6
    bsdf.inputs['Coat Weight'].default_value = 1.0
    bsdf.inputs['Coat Roughness'].default_value = 0.03

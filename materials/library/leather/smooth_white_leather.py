# matfarm: dialect=named blender=5.0
# family: leather
# name: Smooth White Leather
# tags: leather, white, off-white, smooth, upholstery, sofa, satin, soft
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grain = nodes.new('ShaderNodeTexNoise')
    puff = nodes.new('ShaderNodeTexVoronoi')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    lift = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    puff.feature = 'SMOOTH_F1'
    lift.operation = 'MULTIPLY'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(coords.outputs['Object'], puff.inputs['Vector'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(grain.outputs['Fac'], lift.inputs['Value'])
    links.new(puff.outputs['Distance'], height.inputs['Value'])
    links.new(lift.outputs['Value'], height.inputs['Value_002'])
    links.new(grain.outputs['Fac'], rough.inputs['Value'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(hide_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grain.inputs['Scale'].default_value = 180.0
    grain.inputs['Detail'].default_value = 3.0
    grain.inputs['Roughness'].default_value = 0.6
    puff.inputs['Scale'].default_value = 6.0
    puff.inputs['Randomness'].default_value = 0.9
    puff.inputs['Smoothness'].default_value = 0.6
    tone.inputs['Scale'].default_value = 4.0
    tone.inputs['Detail'].default_value = 4.0
    tone.inputs['Roughness'].default_value = 0.5
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.644, 0.591, 0.497, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.7
    hide_ramp.color_ramp.elements[1].color = [0.839, 0.799, 0.723, 1.0]
    lift.inputs['Value_001'].default_value = 0.5
    height.inputs['Value_001'].default_value = -0.6
    rough.inputs['From Min'].default_value = 0.3
    rough.inputs['From Max'].default_value = 0.7
    rough.inputs['To Min'].default_value = 0.42
    rough.inputs['To Max'].default_value = 0.55
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.006
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Sheen Weight'].default_value = 0.15

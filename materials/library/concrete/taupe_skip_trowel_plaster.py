# matfarm: dialect=named blender=5.0
# family: concrete
# name: Taupe Skip-Trowel Plaster
# tags: plaster, textured, bumpy, skip trowel, taupe, beige, wall, rustic
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    trowel_map = nodes.new('ShaderNodeMapping')
    pads = nodes.new('ShaderNodeTexVoronoi')
    swirl = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    ridge = nodes.new('ShaderNodeMapRange')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    pads.feature = 'SMOOTH_F1'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], trowel_map.inputs['Vector'])
    links.new(trowel_map.outputs['Vector'], pads.inputs['Vector'])
    links.new(coords.outputs['Object'], swirl.inputs['Vector'])
    links.new(pads.outputs['Distance'], height.inputs['Value'])
    links.new(swirl.outputs['Fac'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], ridge.inputs['Value'])
    links.new(ridge.outputs['Result'], tone_ramp.inputs['Fac'])
    links.new(ridge.outputs['Result'], bump.inputs['Height'])
    links.new(tone_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    trowel_map.inputs['Rotation'].default_value = [0.0, 0.0, 0.5]
    trowel_map.inputs['Scale'].default_value = [1.0, 1.6, 1.0]
    pads.inputs['Scale'].default_value = 7.0
    pads.inputs['Randomness'].default_value = 1.0
    pads.inputs['Smoothness'].default_value = 0.4
    swirl.inputs['Scale'].default_value = 9.0
    swirl.inputs['Detail'].default_value = 5.0
    swirl.inputs['Roughness'].default_value = 0.5
    swirl.inputs['Distortion'].default_value = 0.8
    height.inputs['Value_001'].default_value = -0.8
    ridge.inputs['From Min'].default_value = 0.0
    ridge.inputs['From Max'].default_value = 0.4
    ridge.inputs['To Min'].default_value = 0.0
    ridge.inputs['To Max'].default_value = 1.0
    tone_ramp.color_ramp.elements[0].position = 0.0
    tone_ramp.color_ramp.elements[0].color = [0.209, 0.162, 0.117, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.6
    tone_ramp.color_ramp.elements[1].color = [0.314, 0.25, 0.195, 1.0]
    stop = tone_ramp.color_ramp.elements.new(1.0)
    stop.color = [0.392, 0.323, 0.254, 1.0]
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.005
    bsdf.inputs['Roughness'].default_value = 0.8
    bsdf.inputs['Specular IOR Level'].default_value = 0.35

# matfarm: dialect=named blender=5.0
# family: tiles
# name: Crazy Paving
# tags: tiles, paving, crazy paving, flagstones, irregular, sandstone, grey, beige, mortar, patio
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    wobble = nodes.new('ShaderNodeTexNoise')
    warp = nodes.new('ShaderNodeMix')
    joints = nodes.new('ShaderNodeTexVoronoi')
    slabs = nodes.new('ShaderNodeTexVoronoi')
    palette = nodes.new('ShaderNodeValToRGB')
    weather = nodes.new('ShaderNodeTexNoise')
    weather_mix = nodes.new('ShaderNodeMix')
    joint_mask = nodes.new('ShaderNodeMapRange')
    mortar_tone = nodes.new('ShaderNodeTexNoise')
    mortar_ramp = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    warp.data_type = 'VECTOR'
    joints.feature = 'DISTANCE_TO_EDGE'
    slabs.feature = 'F1'
    weather_mix.data_type = 'RGBA'
    weather_mix.blend_type = 'OVERLAY'
    surface.data_type = 'RGBA'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], wobble.inputs['Vector'])
    links.new(coords.outputs['Object'], warp.inputs['A'])
    links.new(wobble.outputs['Color'], warp.inputs['B'])
    links.new(warp.outputs['Result'], joints.inputs['Vector'])
    links.new(warp.outputs['Result'], slabs.inputs['Vector'])
    links.new(slabs.outputs['Color'], palette.inputs['Fac'])
    links.new(coords.outputs['Object'], weather.inputs['Vector'])
    links.new(palette.outputs['Color'], weather_mix.inputs['A'])
    links.new(weather.outputs['Color'], weather_mix.inputs['B'])
    links.new(joints.outputs['Distance'], joint_mask.inputs['Value'])
    links.new(coords.outputs['Object'], mortar_tone.inputs['Vector'])
    links.new(mortar_tone.outputs['Fac'], mortar_ramp.inputs['Fac'])
    links.new(joint_mask.outputs['Result'], surface.inputs['Factor'])
    links.new(mortar_ramp.outputs['Color'], surface.inputs['A'])
    links.new(weather_mix.outputs['Result'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(joint_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(weather.outputs['Fac'], height.inputs['Value'])
    links.new(joint_mask.outputs['Result'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    wobble.inputs['Scale'].default_value = 4.0
    wobble.inputs['Detail'].default_value = 3.0
    warp.inputs['Factor'].default_value = 0.06
    joints.inputs['Scale'].default_value = 3.5
    joints.inputs['Randomness'].default_value = 1.0
    slabs.inputs['Scale'].default_value = 3.5
    slabs.inputs['Randomness'].default_value = 1.0
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.17, 0.13, 0.09, 1.0]
    palette.color_ramp.elements[1].position = 1.0
    palette.color_ramp.elements[1].color = [0.25, 0.21, 0.16, 1.0]
    stop = palette.color_ramp.elements.new(0.25)
    stop.color = [0.12, 0.115, 0.11, 1.0]
    stop = palette.color_ramp.elements.new(0.5)
    stop.color = [0.28, 0.18, 0.1, 1.0]
    stop = palette.color_ramp.elements.new(0.75)
    stop.color = [0.16, 0.15, 0.135, 1.0]
    weather.inputs['Scale'].default_value = 12.0
    weather.inputs['Detail'].default_value = 8.0
    weather.inputs['Roughness'].default_value = 0.6
    weather_mix.inputs['Factor'].default_value = 0.35
    joint_mask.inputs['From Min'].default_value = 0.015
    joint_mask.inputs['From Max'].default_value = 0.03
    mortar_tone.inputs['Scale'].default_value = 60.0
    mortar_tone.inputs['Detail'].default_value = 3.0
    mortar_ramp.color_ramp.elements[0].position = 0.3
    mortar_ramp.color_ramp.elements[0].color = [0.1, 0.095, 0.085, 1.0]
    mortar_ramp.color_ramp.elements[1].position = 0.7
    mortar_ramp.color_ramp.elements[1].color = [0.2, 0.19, 0.17, 1.0]
    rough.inputs['To Min'].default_value = 0.95
    rough.inputs['To Max'].default_value = 0.75
    height.inputs['Value_001'].default_value = 0.15
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.01

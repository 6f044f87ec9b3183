# covers: the allowed node types the other programs leave out: Sky (NISHITA default and set, HOSEK_WILKIE), Background, Holdout, Camera Data, Combine/Separate Color (HSL), Hair Info, Light Falloff, Normal (direction), AOV Output, Particle Info, Point Info, Shader to RGB, Tangent, Vector Transform, Color Attribute, Volume Absorption/Info/Principled, Wavelength
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    add_shader = nodes.new('ShaderNodeAddShader')
    background = nodes.new('ShaderNodeBackground')
    holdout = nodes.new('ShaderNodeHoldout')
    sky = nodes.new('ShaderNodeTexSky')
    sky_1 = nodes.new('ShaderNodeTexSky')
    sky_2 = nodes.new('ShaderNodeTexSky')
    camera_data = nodes.new('ShaderNodeCameraData')
    combine_color = nodes.new('ShaderNodeCombineColor')
    separate_color = nodes.new('ShaderNodeSeparateColor')
    hair_info = nodes.new('ShaderNodeHairInfo')
    light_falloff = nodes.new('ShaderNodeLightFalloff')
    normal = nodes.new('ShaderNodeNormal')
    aov = nodes.new('ShaderNodeOutputAOV')
    particle_info = nodes.new('ShaderNodeParticleInfo')
    point_info = nodes.new('ShaderNodePointInfo')
    shader_to_rgb = nodes.new('ShaderNodeShaderToRGB')
    diffuse = nodes.new('ShaderNodeBsdfDiffuse')
    tangent = nodes.new('ShaderNodeTangent')
    vector_transform = nodes.new('ShaderNodeVectorTransform')
    vertex_color = nodes.new('ShaderNodeVertexColor')
    volume_absorption = nodes.new('ShaderNodeVolumeAbsorption')
    volume_info = nodes.new('ShaderNodeVolumeInfo')
    volume_principled = nodes.new('ShaderNodeVolumePrincipled')
    wavelength = nodes.new('ShaderNodeWavelength')
    math = nodes.new('ShaderNodeMath')

    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(volume_principled.outputs[0], material_output.inputs[1])
    links.new(camera_data.outputs[1], mix_shader.inputs[0])
    links.new(add_shader.outputs[0], mix_shader.inputs[1])
    links.new(holdout.outputs[0], mix_shader.inputs[2])
    links.new(background.outputs[0], add_shader.inputs[0])
    links.new(diffuse.outputs[0], add_shader.inputs[1])
    links.new(sky.outputs[0], background.inputs[0])
    links.new(light_falloff.outputs[1], background.inputs[1])
    links.new(combine_color.outputs[0], diffuse.inputs[0])
    links.new(separate_color.outputs[2], combine_color.inputs[0])
    links.new(hair_info.outputs[0], combine_color.inputs[1])
    links.new(normal.outputs[1], combine_color.inputs[2])
    links.new(vertex_color.outputs[0], separate_color.inputs[0])
    links.new(vector_transform.outputs[0], normal.inputs[0])
    links.new(tangent.outputs[0], vector_transform.inputs[0])
    links.new(point_info.outputs[1], math.inputs[0])
    links.new(particle_info.outputs[1], math.inputs[1])
    links.new(math.outputs[0], aov.inputs[1])
    links.new(shader_to_rgb.outputs[0], aov.inputs[0])
    links.new(volume_absorption.outputs[0], shader_to_rgb.inputs[0])
    links.new(volume_info.outputs[2], volume_principled.inputs[2])
    links.new(wavelength.outputs[0], volume_principled.inputs[7])
    links.new(sky_1.outputs[0], diffuse.inputs[2])
    links.new(sky_2.outputs[0], volume_absorption.inputs[0])

    sky.sun_elevation = 0.6
    sky.sun_rotation = 1.2
    sky.altitude = 100.0
    sky.air_density = 2.0
    sky_1.sky_type = 'HOSEK_WILKIE'
    sky_1.turbidity = 4.0
    sky_1.ground_albedo = 0.5
    sky_1.sun_direction = (0.3, 0.4, 0.866)
    sky_2.sky_type = 'PREETHAM'
    combine_color.mode = 'HSL'
    separate_color.mode = 'HSV'
    light_falloff.inputs[0].default_value = 50.0
    light_falloff.inputs[1].default_value = 0.2
    normal.outputs[0].default_value = (0.0, 0.6, 0.8)
    aov.name = 'mask'
    tangent.direction_type = 'RADIAL'
    tangent.axis = 'X'
    vector_transform.vector_type = 'NORMAL'
    vector_transform.convert_from = 'OBJECT'
    vector_transform.convert_to = 'CAMERA'
    vertex_color.layer_name = 'Col'
    volume_absorption.inputs[1].default_value = 0.4
    volume_principled.inputs[0].default_value = [0.7, 0.6, 0.5, 1.0]
    volume_principled.inputs[4].default_value = 0.3
    volume_principled.inputs[10].default_value = 1200.0
    wavelength.inputs[0].default_value = 620.0
    math.operation = 'SMOOTH_MAX'
    math.inputs[2].default_value = 0.25
    background.inputs[1].default_value = 0.8

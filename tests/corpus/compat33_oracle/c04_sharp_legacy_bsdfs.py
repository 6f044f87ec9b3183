# covers: SHARP Glossy (Roughness linked), Glass, Refraction; Anisotropic ASHIKHMIN_SHIRLEY; Velvet (Sigma linked); Subsurface Scattering BURLEY; Separate/Combine RGB and HSV linked; ShaderNodeMix RGBA and VECTOR; Bump Height linked with defaults; Displacement; Hair BSDF; EEVEE Specular; Light Path outputs by index
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    material_output = nodes.new('ShaderNodeOutputMaterial')
    add_shader = nodes.new('ShaderNodeAddShader')
    add_shader_1 = nodes.new('ShaderNodeAddShader')
    add_shader_2 = nodes.new('ShaderNodeAddShader')
    mix_shader = nodes.new('ShaderNodeMixShader')
    glossy = nodes.new('ShaderNodeBsdfGlossy')
    glass = nodes.new('ShaderNodeBsdfGlass')
    refraction = nodes.new('ShaderNodeBsdfRefraction')
    anisotropic = nodes.new('ShaderNodeBsdfAnisotropic')
    velvet = nodes.new('ShaderNodeBsdfVelvet')
    sss = nodes.new('ShaderNodeSubsurfaceScattering')
    hair = nodes.new('ShaderNodeBsdfHair')
    light_path = nodes.new('ShaderNodeLightPath')
    separate_rgb = nodes.new('ShaderNodeSeparateRGB')
    combine_hsv = nodes.new('ShaderNodeCombineHSV')
    separate_hsv = nodes.new('ShaderNodeSeparateHSV')
    combine_rgb = nodes.new('ShaderNodeCombineRGB')
    checker = nodes.new('ShaderNodeTexChecker')
    mix = nodes.new('ShaderNodeMix')
    mix_1 = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')
    displacement = nodes.new('ShaderNodeDisplacement')
    wave = nodes.new('ShaderNodeTexWave')
    eevee_specular = nodes.new('ShaderNodeEeveeSpecular')

    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(displacement.outputs[0], material_output.inputs[2])
    links.new(light_path.outputs[1], mix_shader.inputs[0])
    links.new(add_shader.outputs[0], mix_shader.inputs[1])
    links.new(add_shader_1.outputs[0], mix_shader.inputs[2])
    links.new(glossy.outputs[0], add_shader.inputs[0])
    links.new(glass.outputs[0], add_shader.inputs[1])
    links.new(add_shader_2.outputs[0], add_shader_1.inputs[0])
    links.new(velvet.outputs[0], add_shader_1.inputs[1])
    links.new(refraction.outputs[0], add_shader_2.inputs[0])
    links.new(anisotropic.outputs[0], add_shader_2.inputs[1])
    links.new(wave.outputs[1], glossy.inputs[1])
    links.new(wave.outputs[1], velvet.inputs[1])
    links.new(checker.outputs[0], separate_rgb.inputs[0])
    links.new(separate_rgb.outputs[0], combine_hsv.inputs[2])
    links.new(separate_rgb.outputs[2], combine_hsv.inputs[0])
    links.new(combine_hsv.outputs[0], separate_hsv.inputs[0])
    links.new(separate_hsv.outputs[1], combine_rgb.inputs[0])
    links.new(separate_hsv.outputs[2], combine_rgb.inputs[2])
    links.new(combine_rgb.outputs[0], mix.inputs[6])
    links.new(checker.outputs[1], mix.inputs[0])
    links.new(mix.outputs[2], glass.inputs[0])
    links.new(mix.outputs[2], sss.inputs[0])
    links.new(light_path.outputs[7], mix_1.inputs[4])
    links.new(mix_1.outputs[1], anisotropic.inputs[5])
    links.new(wave.outputs[1], bump.inputs[2])
    links.new(bump.outputs[0], refraction.inputs[3])
    links.new(wave.outputs[1], displacement.inputs[0])
    links.new(combine_hsv.outputs[0], hair.inputs[0])
    links.new(checker.outputs[0], eevee_specular.inputs[0])

    glossy.distribution = 'SHARP'
    glass.distribution = 'SHARP'
    glass.inputs[1].default_value = 0.3
    glass.inputs[2].default_value = 1.52
    refraction.distribution = 'SHARP'
    refraction.inputs[1].default_value = 0.4
    anisotropic.distribution = 'ASHIKHMIN_SHIRLEY'
    anisotropic.inputs[1].default_value = 0.25
    anisotropic.inputs[2].default_value = 0.8
    velvet.inputs[0].default_value = [0.5, 0.1, 0.3, 1.0]
    sss.falloff = 'BURLEY'
    sss.inputs[1].default_value = 0.3
    hair.component = 'Transmission'
    hair.inputs[2].default_value = 0.4
    checker.inputs[3].default_value = 6.0
    mix.data_type = 'RGBA'
    mix.blend_type = 'OVERLAY'
    mix.clamp_result = True
    mix.inputs[7].default_value = [0.3, 0.6, 0.2, 1.0]
    mix_1.data_type = 'VECTOR'
    mix_1.inputs[0].default_value = 0.4
    mix_1.inputs[5].default_value = [0.0, 1.0, 0.0]
    wave.wave_type = 'RINGS'
    wave.inputs[1].default_value = 3.0
    wave.inputs[2].default_value = 4.0
    displacement.inputs[1].default_value = 0.4
    eevee_specular.inputs[1].default_value = [0.2, 0.2, 0.2, 1.0]
    eevee_specular.inputs[6].default_value = 0.5

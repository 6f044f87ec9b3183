# covers: ShaderNodeBsdfRefraction(SHARP), ShaderNodeBsdfGlossy(SHARP, Normal 2 linked), ShaderNodeFresnel(IOR set), ShaderNodeTexChecker, ShaderNodeTexWave(RINGS), ShaderNodeBump(Distance set), ShaderNodeBsdfDiffuse, ShaderNodeMixShader x2
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    fresnel = nodes.new('ShaderNodeFresnel')
    bump = nodes.new('ShaderNodeBump')
    wave_texture = nodes.new('ShaderNodeTexWave')
    mix_shader_1 = nodes.new('ShaderNodeMixShader')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    checker_texture = nodes.new('ShaderNodeTexChecker')
    refraction_bsdf = nodes.new('ShaderNodeBsdfRefraction')
    glossy_bsdf = nodes.new('ShaderNodeBsdfGlossy')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(fresnel.outputs[0], mix_shader.inputs[0])
    links.new(mix_shader_1.outputs[0], mix_shader.inputs[1])
    links.new(glossy_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(bump.outputs[0], fresnel.inputs[1])
    links.new(wave_texture.outputs[1], bump.inputs[2])
    links.new(diffuse_bsdf.outputs[0], mix_shader_1.inputs[1])
    links.new(refraction_bsdf.outputs[0], mix_shader_1.inputs[2])
    links.new(checker_texture.outputs[0], diffuse_bsdf.inputs[0])
    links.new(bump.outputs[0], diffuse_bsdf.inputs[2])
    links.new(bump.outputs[0], refraction_bsdf.inputs[3])
    links.new(bump.outputs[0], glossy_bsdf.inputs[2])

    # Set parameters for each node
    fresnel.inputs[0].default_value = 1.33
    bump.inputs[0].default_value = 0.3
    bump.inputs[1].default_value = 0.02
    wave_texture.inputs[1].default_value = 12.0
    wave_texture.inputs[2].default_value = 3.0
    wave_texture.rings_direction = 'SPHERICAL'
    wave_texture.wave_type = 'RINGS'
    mix_shader_1.inputs[0].default_value = 0.2
    checker_texture.inputs[1].default_value = [0.05, 0.25, 0.35, 1.0]
    checker_texture.inputs[2].default_value = [0.75, 0.78, 0.72, 1.0]
    checker_texture.inputs[3].default_value = 6.0
    refraction_bsdf.inputs[2].default_value = 1.33
    refraction_bsdf.distribution = 'SHARP'
    glossy_bsdf.distribution = 'SHARP'

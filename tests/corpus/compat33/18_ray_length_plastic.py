# covers: ShaderNodeLightPath(Ray Length 7, Ray Depth 8 outputs), ShaderNodeMapRange(SMOOTHSTEP), ShaderNodeMixRGB(SCREEN), ShaderNodeMixShader, ShaderNodeBsdfDiffuse, ShaderNodeTexWave(RINGS), ShaderNodeTexNoise, Principled Roughness 9 linked / Specular 7
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    light_path = nodes.new('ShaderNodeLightPath')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    mix = nodes.new('ShaderNodeMixRGB')
    map_range = nodes.new('ShaderNodeMapRange')
    wave_texture = nodes.new('ShaderNodeTexWave')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(light_path.outputs[8], mix_shader.inputs[0])
    links.new(principled_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(noise_texture.outputs[0], principled_bsdf.inputs[9])
    links.new(map_range.outputs[0], mix.inputs[0])
    links.new(wave_texture.outputs[0], mix.inputs[2])
    links.new(light_path.outputs[7], map_range.inputs[0])
    links.new(noise_texture.outputs[1], wave_texture.inputs[0])

    # Set parameters for each node
    principled_bsdf.inputs[7].default_value = 0.7
    mix.inputs[1].default_value = [0.05, 0.3, 0.55, 1.0]
    mix.blend_type = 'SCREEN'
    map_range.inputs[1].default_value = 2.78
    map_range.inputs[2].default_value = 3.12
    map_range.interpolation_type = 'SMOOTHSTEP'
    wave_texture.inputs[1].default_value = 3.0
    wave_texture.inputs[2].default_value = 2.0
    wave_texture.wave_type = 'RINGS'
    noise_texture.inputs[2].default_value = 3.5
    diffuse_bsdf.inputs[0].default_value = [0.2, 0.05, 0.3, 1.0]

# covers: ShaderNodeBsdfHairPrincipled(MELANIN, Melanin 1 / Melanin Redness 2 / Roughness 5 / Radial Roughness 6 / Coat 7 / IOR 8 / Random Color 10), ShaderNodeBsdfDiffuse, ShaderNodeMixShader, ShaderNodeTexWave(SAW, Detail), ShaderNodeTexNoise, ShaderNodeMapping, ShaderNodeTexCoord(Generated), ShaderNodeValToRGB
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    wave_texture = nodes.new('ShaderNodeTexWave')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    colorramp = nodes.new('ShaderNodeValToRGB')
    principled_hair_bsdf = nodes.new('ShaderNodeBsdfHairPrincipled')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(wave_texture.outputs[1], mix_shader.inputs[0])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(principled_hair_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(mapping.outputs[0], wave_texture.inputs[0])
    links.new(noise_texture.outputs[0], wave_texture.inputs[2])
    links.new(texture_coordinate.outputs[0], mapping.inputs[0])
    links.new(mapping.outputs[0], noise_texture.inputs[0])
    links.new(colorramp.outputs[0], diffuse_bsdf.inputs[0])
    links.new(wave_texture.outputs[1], colorramp.inputs[0])

    # Set parameters for each node
    wave_texture.inputs[1].default_value = 18.0
    wave_texture.inputs[3].default_value = 6.0
    wave_texture.inputs[4].default_value = 3.0
    wave_texture.wave_profile = 'SAW'
    mapping.inputs[3].default_value = [1.0, 0.25, 1.0]
    noise_texture.inputs[2].default_value = 3.0
    noise_texture.inputs[5].default_value = 1.2
    colorramp.color_ramp.elements[0].color = [0.25, 0.15, 0.05, 1.0]
    colorramp.color_ramp.elements[1].color = [0.85, 0.65, 0.32, 1.0]
    principled_hair_bsdf.inputs[1].default_value = 0.25
    principled_hair_bsdf.inputs[2].default_value = 0.6
    principled_hair_bsdf.inputs[5].default_value = 0.25
    principled_hair_bsdf.inputs[6].default_value = 0.4
    principled_hair_bsdf.inputs[7].default_value = 0.1
    principled_hair_bsdf.inputs[8].default_value = 1.5
    principled_hair_bsdf.inputs[10].default_value = 0.3
    principled_hair_bsdf.parametrization = 'MELANIN'

# covers: ShaderNodeBsdfAnisotropic(Anisotropy 2, Rotation 3 set, GGX), Principled Metallic 6 / Anisotropic 10 / Anisotropic Rotation 11 / Roughness 9 linked, ShaderNodeMixShader, ShaderNodeTexNoise(stretched), ShaderNodeMapping(Scale), ShaderNodeTexCoord(UV), ShaderNodeMapRange, ShaderNodeValToRGB
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    colorramp = nodes.new('ShaderNodeValToRGB')
    map_range = nodes.new('ShaderNodeMapRange')
    anisotropic_bsdf = nodes.new('ShaderNodeBsdfAnisotropic')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(noise_texture.outputs[0], mix_shader.inputs[0])
    links.new(principled_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(anisotropic_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(mapping.outputs[0], noise_texture.inputs[0])
    links.new(texture_coordinate.outputs[2], mapping.inputs[0])
    links.new(colorramp.outputs[0], principled_bsdf.inputs[0])
    links.new(map_range.outputs[0], principled_bsdf.inputs[9])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(noise_texture.outputs[0], map_range.inputs[0])
    links.new(colorramp.outputs[0], anisotropic_bsdf.inputs[0])
    links.new(map_range.outputs[0], anisotropic_bsdf.inputs[1])

    # Set parameters for each node
    noise_texture.inputs[2].default_value = 4.0
    noise_texture.inputs[3].default_value = 12.0
    noise_texture.inputs[4].default_value = 0.7
    mapping.inputs[3].default_value = [1.0, 80.0, 1.0]
    principled_bsdf.inputs[6].default_value = 1.0
    principled_bsdf.inputs[10].default_value = 0.8
    principled_bsdf.inputs[11].default_value = 0.25
    colorramp.color_ramp.elements[0].position = 0.3
    colorramp.color_ramp.elements[0].color = [0.45, 0.46, 0.48, 1.0]
    colorramp.color_ramp.elements[1].position = 0.7
    colorramp.color_ramp.elements[1].color = [0.8, 0.81, 0.83, 1.0]
    map_range.inputs[1].default_value = 0.3
    map_range.inputs[2].default_value = 0.7
    map_range.inputs[3].default_value = 0.15
    map_range.inputs[4].default_value = 0.45
    anisotropic_bsdf.inputs[2].default_value = 0.85
    anisotropic_bsdf.inputs[3].default_value = 0.25

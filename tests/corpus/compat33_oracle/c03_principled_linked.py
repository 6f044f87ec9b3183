# covers: Principled v1 with Subsurface, Subsurface Color, Sheen, Sheen Tint, Clearcoat, Specular Tint, Metallic, Transmission Roughness and Emission linked; a second Principled with Base Color linked, Metallic 0.5, Specular Tint 0.3, Subsurface 0.2 constant; a third with Metallic linked and constant tint; subsurface_method BURLEY and RANDOM_WALK_FIXED_RADIUS; distribution MULTI_GGX
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    mix_shader_1 = nodes.new('ShaderNodeMixShader')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    principled_bsdf_1 = nodes.new('ShaderNodeBsdfPrincipled')
    principled_bsdf_2 = nodes.new('ShaderNodeBsdfPrincipled')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    colorramp = nodes.new('ShaderNodeValToRGB')
    layer_weight = nodes.new('ShaderNodeLayerWeight')

    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(principled_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(mix_shader_1.outputs[0], mix_shader.inputs[2])
    links.new(principled_bsdf_1.outputs[0], mix_shader_1.inputs[1])
    links.new(principled_bsdf_2.outputs[0], mix_shader_1.inputs[2])
    links.new(layer_weight.outputs[1], mix_shader.inputs[0])
    links.new(noise_texture.outputs[0], principled_bsdf.inputs[1])
    links.new(colorramp.outputs[0], principled_bsdf.inputs[3])
    links.new(noise_texture.outputs[0], principled_bsdf.inputs[6])
    links.new(voronoi_texture.outputs[0], principled_bsdf.inputs[8])
    links.new(voronoi_texture.outputs[0], principled_bsdf.inputs[12])
    links.new(noise_texture.outputs[0], principled_bsdf.inputs[13])
    links.new(voronoi_texture.outputs[0], principled_bsdf.inputs[14])
    links.new(noise_texture.outputs[0], principled_bsdf.inputs[18])
    links.new(colorramp.outputs[0], principled_bsdf.inputs[19])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(colorramp.outputs[0], principled_bsdf_1.inputs[0])
    links.new(noise_texture.outputs[0], principled_bsdf_2.inputs[6])

    principled_bsdf.inputs[0].default_value = [0.7, 0.3, 0.2, 1.0]
    principled_bsdf.inputs[2].default_value = [0.5, 0.2, 0.1]
    principled_bsdf.inputs[7].default_value = 0.6
    principled_bsdf.inputs[9].default_value = 0.35
    principled_bsdf.inputs[15].default_value = 0.2
    principled_bsdf.inputs[17].default_value = 0.1
    principled_bsdf.inputs[20].default_value = 2.0
    principled_bsdf.subsurface_method = 'BURLEY'
    principled_bsdf_1.inputs[1].default_value = 0.2
    principled_bsdf_1.inputs[3].default_value = [0.9, 0.4, 0.3, 1.0]
    principled_bsdf_1.inputs[6].default_value = 0.5
    principled_bsdf_1.inputs[8].default_value = 0.3
    principled_bsdf_1.inputs[12].default_value = 0.7
    principled_bsdf_1.inputs[13].default_value = 0.8
    principled_bsdf_1.inputs[14].default_value = 0.6
    principled_bsdf_1.inputs[18].default_value = 0.4
    principled_bsdf_1.subsurface_method = 'RANDOM_WALK_FIXED_RADIUS'
    principled_bsdf_1.distribution = 'MULTI_GGX'
    principled_bsdf_2.inputs[0].default_value = [0.2, 0.4, 0.8, 1.0]
    principled_bsdf_2.inputs[8].default_value = 0.5
    principled_bsdf_2.inputs[16].default_value = 1.33
    principled_bsdf_2.inputs[17].default_value = 1.0
    principled_bsdf_2.inputs[21].default_value = 0.8
    noise_texture.inputs[2].default_value = 8.0
    voronoi_texture.inputs[2].default_value = 12.0
    colorramp.color_ramp.elements[0].color = [0.4, 0.1, 0.05, 1.0]
    colorramp.color_ramp.elements[1].color = [0.9, 0.6, 0.5, 1.0]
    layer_weight.inputs[0].default_value = 0.3

# covers: Musgrave RIDGED Detail exactly 1.0, FBM Detail 0.3 with its output unlinked, MULTIFRACTAL Detail linked with its output unlinked; Noise 4D Roughness 1.5 and -0.2; Principled Specular Tint linked with Metallic 0 and Base Color linked, Specular Tint 0.4 with Metallic 0 and Base Color linked, Emission and Sheen Tint linked, Clearcoat 0.5 with Clearcoat Normal linked; a Principled with Subsurface 0.3, Metallic 0.2 and Specular Tint 0.6 all constant; Velvet Sigma constant; material blend_method BLEND, shadow_method, backface culling
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    principled_bsdf_1 = nodes.new('ShaderNodeBsdfPrincipled')
    ridged = nodes.new('ShaderNodeTexMusgrave')
    fbm = nodes.new('ShaderNodeTexMusgrave')
    multifractal = nodes.new('ShaderNodeTexMusgrave')
    noise = nodes.new('ShaderNodeTexNoise')
    noise_1 = nodes.new('ShaderNodeTexNoise')
    checker = nodes.new('ShaderNodeTexChecker')
    bump = nodes.new('ShaderNodeBump')
    velvet = nodes.new('ShaderNodeBsdfVelvet')
    add_shader = nodes.new('ShaderNodeAddShader')
    add_shader_1 = nodes.new('ShaderNodeAddShader')
    principled_bsdf_2 = nodes.new('ShaderNodeBsdfPrincipled')

    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(principled_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(add_shader.outputs[0], mix_shader.inputs[2])
    links.new(principled_bsdf_1.outputs[0], add_shader.inputs[0])
    links.new(add_shader_1.outputs[0], add_shader.inputs[1])
    links.new(velvet.outputs[0], add_shader_1.inputs[0])
    links.new(principled_bsdf_2.outputs[0], add_shader_1.inputs[1])
    links.new(ridged.outputs[0], mix_shader.inputs[0])
    links.new(noise.outputs[0], multifractal.inputs[3])
    links.new(checker.outputs[0], principled_bsdf.inputs[0])
    links.new(noise.outputs[0], principled_bsdf.inputs[8])
    links.new(noise_1.outputs[1], principled_bsdf.inputs[19])
    links.new(noise.outputs[0], principled_bsdf.inputs[13])
    links.new(checker.outputs[0], principled_bsdf_1.inputs[0])
    links.new(bump.outputs[0], principled_bsdf_1.inputs[23])
    links.new(noise_1.outputs[0], bump.inputs[2])

    ridged.musgrave_type = 'RIDGED_MULTIFRACTAL'
    ridged.inputs[3].default_value = 1.0
    ridged.inputs[6].default_value = 0.5
    fbm.inputs[3].default_value = 0.3
    multifractal.musgrave_type = 'MULTIFRACTAL'
    noise.noise_dimensions = '4D'
    noise.inputs[1].default_value = 1.3
    noise.inputs[4].default_value = 1.5
    noise_1.inputs[4].default_value = -0.2
    principled_bsdf.inputs[12].default_value = 0.4
    principled_bsdf.inputs[20].default_value = 3.0
    principled_bsdf_1.inputs[8].default_value = 0.4
    principled_bsdf_1.inputs[14].default_value = 0.5
    principled_bsdf_1.inputs[15].default_value = 0.05
    velvet.inputs[1].default_value = 0.6
    checker.inputs[3].default_value = 9.0
    principled_bsdf_2.inputs[0].default_value = [0.6, 0.5, 0.2, 1.0]
    principled_bsdf_2.inputs[1].default_value = 0.3
    principled_bsdf_2.inputs[3].default_value = [0.9, 0.2, 0.1, 1.0]
    principled_bsdf_2.inputs[6].default_value = 0.2
    principled_bsdf_2.inputs[8].default_value = 0.6
    principled_bsdf_2.inputs[12].default_value = 0.3
    material.blend_method = 'BLEND'
    material.shadow_method = 'CLIP'
    material.use_backface_culling = True
    material.show_transparent_back = False

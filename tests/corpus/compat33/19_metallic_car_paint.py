# covers: Principled Metallic 6 / Specular Tint 8 / Roughness 9 / Clearcoat 14 / Clearcoat Roughness 15 / Clearcoat Normal 23 (Bump), ShaderNodeLayerWeight(Fresnel output 0), ShaderNodeTexVoronoi(Color output flakes), ShaderNodeRGBToBW, ShaderNodeMixRGB(MIX, LIGHTEN), ShaderNodeTexNoise(orange peel), ShaderNodeBump(Distance set)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    mix = nodes.new('ShaderNodeMixRGB')
    layer_weight = nodes.new('ShaderNodeLayerWeight')
    mix_1 = nodes.new('ShaderNodeMixRGB')
    rgb_to_bw = nodes.new('ShaderNodeRGBToBW')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    bump = nodes.new('ShaderNodeBump')
    noise_texture = nodes.new('ShaderNodeTexNoise')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[23])
    links.new(layer_weight.outputs[0], mix.inputs[0])
    links.new(mix_1.outputs[0], mix.inputs[1])
    links.new(rgb_to_bw.outputs[0], mix_1.inputs[2])
    links.new(voronoi_texture.outputs[1], rgb_to_bw.inputs[0])
    links.new(noise_texture.outputs[0], bump.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[6].default_value = 0.9
    principled_bsdf.inputs[8].default_value = 0.4
    principled_bsdf.inputs[9].default_value = 0.35
    principled_bsdf.inputs[14].default_value = 1.0
    principled_bsdf.inputs[15].default_value = 0.05
    mix.inputs[2].default_value = [0.03, 0.0, 0.08, 1.0]
    layer_weight.inputs[0].default_value = 0.65
    mix_1.inputs[0].default_value = 0.35
    mix_1.inputs[1].default_value = [0.5, 0.02, 0.05, 1.0]
    mix_1.blend_type = 'LIGHTEN'
    voronoi_texture.inputs[2].default_value = 120.0
    bump.inputs[0].default_value = 0.08
    bump.inputs[1].default_value = 0.1
    noise_texture.inputs[2].default_value = 30.0

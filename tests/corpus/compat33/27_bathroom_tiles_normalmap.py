# covers: ShaderNodeNormalMap(Strength, Color linked), ShaderNodeTexBrick(offset 0 square tiles), ShaderNodeSeparateRGB, ShaderNodeCombineRGB, ShaderNodeTexNoise(Color), ShaderNodeMixRGB(MIX, SUBTRACT), Principled Specular 7 / IOR 16 / Roughness 9 / Normal 22
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    combine_rgb = nodes.new('ShaderNodeCombineRGB')
    separate_rgb = nodes.new('ShaderNodeSeparateRGB')
    mix = nodes.new('ShaderNodeMixRGB')
    brick_texture = nodes.new('ShaderNodeTexBrick')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    normal_map = nodes.new('ShaderNodeNormalMap')
    mix_1 = nodes.new('ShaderNodeMixRGB')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(combine_rgb.outputs[0], principled_bsdf.inputs[0])
    links.new(brick_texture.outputs[1], principled_bsdf.inputs[9])
    links.new(normal_map.outputs[0], principled_bsdf.inputs[22])
    links.new(separate_rgb.outputs[2], combine_rgb.inputs[0])
    links.new(separate_rgb.outputs[1], combine_rgb.inputs[1])
    links.new(separate_rgb.outputs[0], combine_rgb.inputs[2])
    links.new(mix.outputs[0], separate_rgb.inputs[0])
    links.new(brick_texture.outputs[0], mix.inputs[1])
    links.new(noise_texture.outputs[0], mix.inputs[2])
    links.new(mix_1.outputs[0], normal_map.inputs[1])
    links.new(brick_texture.outputs[1], mix_1.inputs[0])
    links.new(noise_texture.outputs[1], mix_1.inputs[1])

    # Set parameters for each node
    principled_bsdf.inputs[7].default_value = 0.8
    principled_bsdf.inputs[16].default_value = 1.52
    mix.inputs[0].default_value = 0.15
    mix.blend_type = 'SUBTRACT'
    brick_texture.inputs[1].default_value = [0.75, 0.72, 0.6, 1.0]
    brick_texture.inputs[2].default_value = [0.6, 0.62, 0.5, 1.0]
    brick_texture.inputs[3].default_value = [0.4, 0.4, 0.42, 1.0]
    brick_texture.inputs[4].default_value = 3.0
    brick_texture.inputs[5].default_value = 0.03
    brick_texture.inputs[8].default_value = 0.33
    brick_texture.inputs[9].default_value = 0.33
    brick_texture.offset = 0.0
    noise_texture.inputs[2].default_value = 25.0
    normal_map.inputs[0].default_value = 0.15
    mix_1.inputs[2].default_value = [0.5, 0.5, 1.0, 1.0]

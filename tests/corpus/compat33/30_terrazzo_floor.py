# covers: ShaderNodeTexWhiteNoise(Color output from Voronoi Position), ShaderNodeTexVoronoi(Position output 2, Distance), ShaderNodeHueSaturation, ShaderNodeBrightContrast, ShaderNodeGamma, ShaderNodeInvert, ShaderNodeRGBToBW, ShaderNodeMath(LESS_THAN), ShaderNodeMixRGB(MIX), ShaderNodeTexNoise, Principled Roughness 9 / Specular 7
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    gamma = nodes.new('ShaderNodeGamma')
    mix = nodes.new('ShaderNodeMixRGB')
    less_than = nodes.new('ShaderNodeMath')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    bright_contrast = nodes.new('ShaderNodeBrightContrast')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    hue_saturation_value = nodes.new('ShaderNodeHueSaturation')
    white_noise_texture = nodes.new('ShaderNodeTexWhiteNoise')
    invert = nodes.new('ShaderNodeInvert')
    rgb_to_bw = nodes.new('ShaderNodeRGBToBW')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(gamma.outputs[0], principled_bsdf.inputs[0])
    links.new(invert.outputs[0], principled_bsdf.inputs[9])
    links.new(mix.outputs[0], gamma.inputs[0])
    links.new(less_than.outputs[0], mix.inputs[0])
    links.new(bright_contrast.outputs[0], mix.inputs[1])
    links.new(hue_saturation_value.outputs[0], mix.inputs[2])
    links.new(voronoi_texture.outputs[0], less_than.inputs[0])
    links.new(noise_texture.outputs[1], bright_contrast.inputs[0])
    links.new(white_noise_texture.outputs[1], hue_saturation_value.inputs[4])
    links.new(voronoi_texture.outputs[2], white_noise_texture.inputs[0])
    links.new(rgb_to_bw.outputs[0], invert.inputs[1])
    links.new(mix.outputs[0], rgb_to_bw.inputs[0])

    # Set parameters for each node
    principled_bsdf.inputs[7].default_value = 0.6
    gamma.inputs[1].default_value = 1.6
    less_than.inputs[1].default_value = 0.42
    less_than.operation = 'LESS_THAN'
    voronoi_texture.inputs[2].default_value = 14.0
    voronoi_texture.inputs[5].default_value = 0.9
    bright_contrast.inputs[1].default_value = -0.05
    bright_contrast.inputs[2].default_value = -0.4
    noise_texture.inputs[2].default_value = 30.0
    hue_saturation_value.inputs[1].default_value = 0.9
    hue_saturation_value.inputs[2].default_value = 0.6
    invert.inputs[0].default_value = 0.6

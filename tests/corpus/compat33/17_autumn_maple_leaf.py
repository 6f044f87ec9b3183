# covers: ShaderNodeBsdfTranslucent, ShaderNodeBsdfDiffuse, ShaderNodeMixShader, ShaderNodeSeparateHSV, ShaderNodeCombineHSV, ShaderNodeMath(ADD, MULTIPLY), ShaderNodeTexNoise(Color output), ShaderNodeTexWave(veins), ShaderNodeValToRGB, ShaderNodeMixRGB(DARKEN)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    mix = nodes.new('ShaderNodeMixRGB')
    colorramp = nodes.new('ShaderNodeValToRGB')
    wave_texture = nodes.new('ShaderNodeTexWave')
    combine_hsv = nodes.new('ShaderNodeCombineHSV')
    add = nodes.new('ShaderNodeMath')
    multiply = nodes.new('ShaderNodeMath')
    separate_hsv = nodes.new('ShaderNodeSeparateHSV')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    translucent_bsdf = nodes.new('ShaderNodeBsdfTranslucent')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(translucent_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(mix.outputs[0], diffuse_bsdf.inputs[0])
    links.new(colorramp.outputs[0], mix.inputs[0])
    links.new(combine_hsv.outputs[0], mix.inputs[1])
    links.new(wave_texture.outputs[1], colorramp.inputs[0])
    links.new(add.outputs[0], combine_hsv.inputs[0])
    links.new(separate_hsv.outputs[2], combine_hsv.inputs[2])
    links.new(multiply.outputs[0], add.inputs[0])
    links.new(separate_hsv.outputs[0], multiply.inputs[0])
    links.new(noise_texture.outputs[1], separate_hsv.inputs[0])
    links.new(mix.outputs[0], translucent_bsdf.inputs[0])

    # Set parameters for each node
    mix_shader.inputs[0].default_value = 0.3
    mix.inputs[2].default_value = [0.25, 0.08, 0.02, 1.0]
    mix.blend_type = 'DARKEN'
    colorramp.color_ramp.elements[0].position = 0.9
    colorramp.color_ramp.elements[1].color = [0.8, 0.8, 0.8, 1.0]
    wave_texture.inputs[1].default_value = 6.0
    wave_texture.inputs[2].default_value = 4.0
    wave_texture.inputs[3].default_value = 3.0
    wave_texture.bands_direction = 'DIAGONAL'
    wave_texture.wave_profile = 'SAW'
    combine_hsv.inputs[1].default_value = 0.85
    add.inputs[1].default_value = 0.02
    multiply.inputs[1].default_value = 0.12
    multiply.operation = 'MULTIPLY'
    noise_texture.inputs[2].default_value = 2.5
    noise_texture.inputs[3].default_value = 5.0

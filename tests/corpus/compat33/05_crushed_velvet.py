# covers: ShaderNodeBsdfVelvet(Sigma), ShaderNodeLayerWeight(Facing), ShaderNodeMixShader, ShaderNodeBsdfDiffuse, ShaderNodeTexNoise(Distortion 5 set), ShaderNodeValToRGB, ShaderNodeBump
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    layer_weight = nodes.new('ShaderNodeLayerWeight')
    bump = nodes.new('ShaderNodeBump')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    colorramp = nodes.new('ShaderNodeValToRGB')
    velvet_bsdf = nodes.new('ShaderNodeBsdfVelvet')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(layer_weight.outputs[1], mix_shader.inputs[0])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(velvet_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(bump.outputs[0], layer_weight.inputs[1])
    links.new(noise_texture.outputs[0], bump.inputs[2])
    links.new(colorramp.outputs[0], diffuse_bsdf.inputs[0])
    links.new(bump.outputs[0], diffuse_bsdf.inputs[2])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(colorramp.outputs[0], velvet_bsdf.inputs[0])
    links.new(bump.outputs[0], velvet_bsdf.inputs[2])

    # Set parameters for each node
    layer_weight.inputs[0].default_value = 0.35
    bump.inputs[0].default_value = 0.2
    bump.inputs[1].default_value = 0.3
    noise_texture.inputs[2].default_value = 6.0
    noise_texture.inputs[3].default_value = 8.0
    noise_texture.inputs[4].default_value = 0.65
    noise_texture.inputs[5].default_value = 3.5
    diffuse_bsdf.inputs[1].default_value = 0.6
    colorramp.color_ramp.elements[0].position = 0.35
    colorramp.color_ramp.elements[0].color = [0.08, 0.005, 0.03, 1.0]
    colorramp.color_ramp.elements[1].position = 0.68
    colorramp.color_ramp.elements[1].color = [0.5, 0.03, 0.15, 1.0]
    velvet_bsdf.inputs[1].default_value = 0.55

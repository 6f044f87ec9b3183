import bpy

def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    brick_texture = nodes.new('ShaderNodeTexBrick')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    mix = nodes.new('ShaderNodeMixRGB')
    bump = nodes.new('ShaderNodeBump')
    musgrave_texture = nodes.new('ShaderNodeTexMusgrave')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(brick_texture.outputs[0], mix.inputs[1])
    links.new(noise_texture.outputs[1], mix.inputs[2])
    links.new(brick_texture.outputs[1], bump.inputs[2])
    links.new(musgrave_texture.outputs[0], mix.inputs[0])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.85
    principled_bsdf.inputs[7].default_value = 0.2
    brick_texture.inputs[1].default_value = [0.45, 0.09, 0.05, 1.0]
    brick_texture.inputs[2].default_value = [0.6, 0.18, 0.1, 1.0]
    brick_texture.inputs[3].default_value = [0.55, 0.52, 0.48, 1.0]
    brick_texture.inputs[4].default_value = 4.0
    brick_texture.inputs[5].default_value = 0.025
    noise_texture.inputs[2].default_value = 30.0
    noise_texture.inputs[3].default_value = 6.0
    mix.blend_type = 'OVERLAY'
    bump.inputs[0].default_value = 0.6
    bump.inputs[1].default_value = 0.05
    musgrave_texture.inputs[2].default_value = 6.0
    musgrave_texture.inputs[3].default_value = 4.0

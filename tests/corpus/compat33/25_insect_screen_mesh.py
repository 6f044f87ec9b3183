# covers: ShaderNodeWireframe(Size), ShaderNodeBsdfTransparent, ShaderNodeMixShader, ShaderNodeMath(FRACT, PINGPONG, MAXIMUM, GREATER_THAN), ShaderNodeSeparateXYZ, ShaderNodeMapping, ShaderNodeTexCoord(UV), ShaderNodeTexNoise, Principled Metallic 6 / Roughness 9
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    maximum = nodes.new('ShaderNodeMath')
    greater_than = nodes.new('ShaderNodeMath')
    maximum_1 = nodes.new('ShaderNodeMath')
    pingpong = nodes.new('ShaderNodeMath')
    separate_xyz = nodes.new('ShaderNodeSeparateXYZ')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    pingpong_1 = nodes.new('ShaderNodeMath')
    wireframe = nodes.new('ShaderNodeWireframe')
    transparent_bsdf = nodes.new('ShaderNodeBsdfTransparent')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    noise_texture = nodes.new('ShaderNodeTexNoise')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(maximum.outputs[0], mix_shader.inputs[0])
    links.new(transparent_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(principled_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(greater_than.outputs[0], maximum.inputs[0])
    links.new(wireframe.outputs[0], maximum.inputs[1])
    links.new(maximum_1.outputs[0], greater_than.inputs[0])
    links.new(pingpong.outputs[0], maximum_1.inputs[0])
    links.new(pingpong_1.outputs[0], maximum_1.inputs[1])
    links.new(separate_xyz.outputs[0], pingpong.inputs[0])
    links.new(mapping.outputs[0], separate_xyz.inputs[0])
    links.new(texture_coordinate.outputs[2], mapping.inputs[0])
    links.new(separate_xyz.outputs[1], pingpong_1.inputs[0])
    links.new(noise_texture.outputs[0], principled_bsdf.inputs[9])

    # Set parameters for each node
    maximum.operation = 'MAXIMUM'
    greater_than.inputs[1].default_value = 0.38
    greater_than.operation = 'GREATER_THAN'
    maximum_1.operation = 'MAXIMUM'
    pingpong.operation = 'PINGPONG'
    mapping.inputs[3].default_value = [40.0, 40.0, 1.0]
    pingpong_1.operation = 'PINGPONG'
    wireframe.inputs[0].default_value = 0.02
    transparent_bsdf.inputs[0].default_value = [0.9, 0.9, 0.9, 1.0]
    principled_bsdf.inputs[0].default_value = [0.12, 0.12, 0.13, 1.0]
    principled_bsdf.inputs[6].default_value = 0.8
    noise_texture.inputs[2].default_value = 20.0

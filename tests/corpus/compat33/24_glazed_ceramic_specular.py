# covers: ShaderNodeEeveeSpecular(Base Color / Specular / Roughness / Clear Coat), ShaderNodeBsdfDiffuse, ShaderNodeMixShader, ShaderNodeTexChecker, ShaderNodeTexMagic, ShaderNodeMixRGB(MULTIPLY), ShaderNodeTexCoord(Object)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    checker_texture = nodes.new('ShaderNodeTexChecker')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    mix = nodes.new('ShaderNodeMixRGB')
    magic_texture = nodes.new('ShaderNodeTexMagic')
    specular_bsdf = nodes.new('ShaderNodeEeveeSpecular')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(checker_texture.outputs[1], mix_shader.inputs[0])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(specular_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(texture_coordinate.outputs[3], checker_texture.inputs[0])
    links.new(mix.outputs[0], diffuse_bsdf.inputs[0])
    links.new(magic_texture.outputs[0], mix.inputs[2])
    links.new(texture_coordinate.outputs[3], magic_texture.inputs[0])
    links.new(mix.outputs[0], specular_bsdf.inputs[0])

    # Set parameters for each node
    checker_texture.inputs[3].default_value = 2.0
    mix.inputs[0].default_value = 0.6
    mix.inputs[1].default_value = [0.15, 0.45, 0.4, 1.0]
    mix.blend_type = 'MULTIPLY'
    magic_texture.inputs[1].default_value = 2.5
    magic_texture.inputs[2].default_value = 1.8
    magic_texture.turbulence_depth = 4
    specular_bsdf.inputs[1].default_value = [0.2, 0.2, 0.2, 1.0]
    specular_bsdf.inputs[2].default_value = 0.05
    specular_bsdf.inputs[6].default_value = 0.8

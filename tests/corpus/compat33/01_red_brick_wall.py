# covers: ShaderNodeTexBrick, ShaderNodeTexCoord(UV), ShaderNodeMapping, ShaderNodeTexNoise, ShaderNodeValToRGB, ShaderNodeMixRGB(MULTIPLY), ShaderNodeBump(Distance set, invert), Principled Base Color 0 / Roughness 9 / Normal 22
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    mix = nodes.new('ShaderNodeMixRGB')
    brick_texture = nodes.new('ShaderNodeTexBrick')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    colorramp = nodes.new('ShaderNodeValToRGB')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    bump = nodes.new('ShaderNodeBump')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(brick_texture.outputs[0], mix.inputs[1])
    links.new(colorramp.outputs[0], mix.inputs[2])
    links.new(mapping.outputs[0], brick_texture.inputs[0])
    links.new(texture_coordinate.outputs[2], mapping.inputs[0])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(mapping.outputs[0], noise_texture.inputs[0])
    links.new(brick_texture.outputs[1], bump.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.85
    mix.inputs[0].default_value = 0.7
    mix.blend_type = 'MULTIPLY'
    brick_texture.inputs[1].default_value = [0.42, 0.09, 0.04, 1.0]
    brick_texture.inputs[2].default_value = [0.28, 0.06, 0.03, 1.0]
    brick_texture.inputs[3].default_value = [0.55, 0.52, 0.48, 1.0]
    brick_texture.inputs[4].default_value = 4.0
    brick_texture.inputs[5].default_value = 0.025
    brick_texture.inputs[7].default_value = 0.2
    mapping.inputs[3].default_value = [1.5, 1.5, 1.0]
    colorramp.color_ramp.elements[0].position = 0.3
    colorramp.color_ramp.elements[0].color = [0.55, 0.5, 0.45, 1.0]
    colorramp.color_ramp.elements[1].position = 0.7
    noise_texture.inputs[2].default_value = 18.0
    noise_texture.inputs[3].default_value = 6.0
    bump.inputs[0].default_value = 0.6
    bump.inputs[1].default_value = 0.05
    bump.invert = True

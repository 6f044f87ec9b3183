# covers: ShaderNodeBsdfToon(DIFFUSE and GLOSSY, Size/Smooth), ShaderNodeAddShader, ShaderNodeTexChecker, ShaderNodeTexBrick(square tiles, offset 0), ShaderNodeMixRGB(ADD), ShaderNodeMapping(Rotation), ShaderNodeTexCoord(UV)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    add_shader = nodes.new('ShaderNodeAddShader')
    toon_bsdf = nodes.new('ShaderNodeBsdfToon')
    mix = nodes.new('ShaderNodeMixRGB')
    brick_texture = nodes.new('ShaderNodeTexBrick')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    checker_texture = nodes.new('ShaderNodeTexChecker')
    toon_bsdf_1 = nodes.new('ShaderNodeBsdfToon')

    # Create links to connect nodes
    links.new(add_shader.outputs[0], material_output.inputs[0])
    links.new(toon_bsdf.outputs[0], add_shader.inputs[0])
    links.new(toon_bsdf_1.outputs[0], add_shader.inputs[1])
    links.new(mix.outputs[0], toon_bsdf.inputs[0])
    links.new(brick_texture.outputs[0], mix.inputs[1])
    links.new(checker_texture.outputs[0], mix.inputs[2])
    links.new(mapping.outputs[0], brick_texture.inputs[0])
    links.new(texture_coordinate.outputs[2], mapping.inputs[0])
    links.new(mapping.outputs[0], checker_texture.inputs[0])

    # Set parameters for each node
    toon_bsdf.inputs[1].default_value = 0.7
    toon_bsdf.inputs[2].default_value = 0.05
    mix.inputs[0].default_value = 0.3
    mix.blend_type = 'ADD'
    brick_texture.inputs[1].default_value = [0.1, 0.35, 0.55, 1.0]
    brick_texture.inputs[2].default_value = [0.12, 0.4, 0.6, 1.0]
    brick_texture.inputs[3].default_value = [0.85, 0.85, 0.82, 1.0]
    brick_texture.inputs[4].default_value = 6.0
    brick_texture.inputs[5].default_value = 0.03
    brick_texture.inputs[8].default_value = 0.25
    brick_texture.offset = 0.0
    mapping.inputs[2].default_value = [0.0, 0.0, 0.785]
    checker_texture.inputs[1].default_value = [0.3, 0.1, 0.05, 1.0]
    checker_texture.inputs[2].default_value = [0.05, 0.05, 0.05, 1.0]
    checker_texture.inputs[3].default_value = 12.0
    toon_bsdf_1.inputs[0].default_value = [0.2, 0.2, 0.2, 1.0]
    toon_bsdf_1.inputs[1].default_value = 0.05
    toon_bsdf_1.inputs[2].default_value = 0.1
    toon_bsdf_1.component = 'GLOSSY'

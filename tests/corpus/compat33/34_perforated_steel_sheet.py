# covers: Principled Alpha 21 linked / Metallic 6 / Roughness 9 / Anisotropic 10, ShaderNodeVectorMath(FRACTION, SUBTRACT, LENGTH Value output), ShaderNodeMath(GREATER_THAN), ShaderNodeMapping(Scale), ShaderNodeTexCoord(UV), ShaderNodeTexNoise(stretched), ShaderNodeMapRange, ShaderNodeBump(Distance set)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    map_range = nodes.new('ShaderNodeMapRange')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    greater_than = nodes.new('ShaderNodeMath')
    length = nodes.new('ShaderNodeVectorMath')
    subtract = nodes.new('ShaderNodeVectorMath')
    fraction = nodes.new('ShaderNodeVectorMath')
    mapping_1 = nodes.new('ShaderNodeMapping')
    bump = nodes.new('ShaderNodeBump')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(map_range.outputs[0], principled_bsdf.inputs[9])
    links.new(greater_than.outputs[0], principled_bsdf.inputs[21])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(noise_texture.outputs[0], map_range.inputs[0])
    links.new(mapping.outputs[0], noise_texture.inputs[0])
    links.new(texture_coordinate.outputs[2], mapping.inputs[0])
    links.new(length.outputs[1], greater_than.inputs[0])
    links.new(subtract.outputs[0], length.inputs[0])
    links.new(fraction.outputs[0], subtract.inputs[0])
    links.new(mapping_1.outputs[0], fraction.inputs[0])
    links.new(texture_coordinate.outputs[2], mapping_1.inputs[0])
    links.new(length.outputs[1], bump.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[0].default_value = [0.6, 0.6, 0.62, 1.0]
    principled_bsdf.inputs[6].default_value = 1.0
    principled_bsdf.inputs[10].default_value = 0.6
    map_range.inputs[3].default_value = 0.2
    map_range.inputs[4].default_value = 0.45
    noise_texture.inputs[3].default_value = 8.0
    mapping.inputs[3].default_value = [60.0, 1.0, 1.0]
    greater_than.inputs[1].default_value = 0.3
    greater_than.operation = 'GREATER_THAN'
    length.operation = 'LENGTH'
    subtract.inputs[1].default_value = [0.5, 0.5, 0.0]
    subtract.operation = 'SUBTRACT'
    fraction.operation = 'FRACTION'
    mapping_1.inputs[3].default_value = [14.0, 14.0, 1.0]
    bump.inputs[0].default_value = 0.6
    bump.inputs[1].default_value = 0.03

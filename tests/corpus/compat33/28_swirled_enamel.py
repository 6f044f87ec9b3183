# covers: ShaderNodeTexMagic(turbulence_depth, Distortion), ShaderNodeVectorRotate(Z_AXIS, AXIS_ANGLE), ShaderNodeVectorMath(MULTIPLY, LENGTH Value output, ADD), ShaderNodeMath(SINE, MULTIPLY), ShaderNodeTexCoord(Object), ShaderNodeCombineXYZ, ShaderNodeMixRGB(HUE), Principled Clearcoat 14
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    mix = nodes.new('ShaderNodeMixRGB')
    sine = nodes.new('ShaderNodeMath')
    multiply = nodes.new('ShaderNodeMath')
    length = nodes.new('ShaderNodeVectorMath')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    magic_texture = nodes.new('ShaderNodeTexMagic')
    multiply_1 = nodes.new('ShaderNodeVectorMath')
    add = nodes.new('ShaderNodeVectorMath')
    vector_rotate = nodes.new('ShaderNodeVectorRotate')
    vector_rotate_1 = nodes.new('ShaderNodeVectorRotate')
    combine_xyz = nodes.new('ShaderNodeCombineXYZ')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(sine.outputs[0], mix.inputs[0])
    links.new(magic_texture.outputs[0], mix.inputs[1])
    links.new(multiply.outputs[0], sine.inputs[0])
    links.new(length.outputs[1], multiply.inputs[0])
    links.new(texture_coordinate.outputs[3], length.inputs[0])
    links.new(multiply_1.outputs[0], magic_texture.inputs[0])
    links.new(add.outputs[0], multiply_1.inputs[0])
    links.new(vector_rotate.outputs[0], add.inputs[0])
    links.new(combine_xyz.outputs[0], add.inputs[1])
    links.new(vector_rotate_1.outputs[0], vector_rotate.inputs[0])
    links.new(length.outputs[1], vector_rotate.inputs[3])
    links.new(texture_coordinate.outputs[3], vector_rotate_1.inputs[0])
    links.new(sine.outputs[0], combine_xyz.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.25
    principled_bsdf.inputs[14].default_value = 0.6
    mix.inputs[2].default_value = [0.8, 0.2, 0.1, 1.0]
    mix.blend_type = 'HUE'
    sine.operation = 'SINE'
    multiply.inputs[1].default_value = 9.0
    multiply.operation = 'MULTIPLY'
    length.operation = 'LENGTH'
    magic_texture.inputs[1].default_value = 1.5
    magic_texture.inputs[2].default_value = 2.2
    magic_texture.turbulence_depth = 5
    multiply_1.inputs[1].default_value = [1.5, 1.5, 1.5]
    multiply_1.operation = 'MULTIPLY'
    vector_rotate_1.inputs[1].default_value = [0.3, -0.2, 0.0]
    vector_rotate_1.inputs[3].default_value = 0.6
    vector_rotate_1.rotation_type = 'Z_AXIS'

# covers: ShaderNodeTexGradient(RADIAL, SPHERICAL), ShaderNodeMapRange(STEPPED, Steps 5), ShaderNodeClamp(RANGE), ShaderNodeMath(MULTIPLY_ADD, MODULO), ShaderNodeValToRGB(CONSTANT), ShaderNodeMapping(Location), ShaderNodeTexCoord(Object), ShaderNodeTexNoise, ShaderNodeBump, Principled Clearcoat 14
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    colorramp = nodes.new('ShaderNodeValToRGB')
    multiply_add = nodes.new('ShaderNodeMath')
    modulo = nodes.new('ShaderNodeMath')
    map_range = nodes.new('ShaderNodeMapRange')
    gradient_texture = nodes.new('ShaderNodeTexGradient')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    clamp = nodes.new('ShaderNodeClamp')
    gradient_texture_1 = nodes.new('ShaderNodeTexGradient')
    mapping = nodes.new('ShaderNodeMapping')
    bump = nodes.new('ShaderNodeBump')
    noise_texture = nodes.new('ShaderNodeTexNoise')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(colorramp.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(multiply_add.outputs[0], colorramp.inputs[0])
    links.new(modulo.outputs[0], multiply_add.inputs[0])
    links.new(clamp.outputs[0], multiply_add.inputs[2])
    links.new(map_range.outputs[0], modulo.inputs[0])
    links.new(gradient_texture.outputs[1], map_range.inputs[0])
    links.new(texture_coordinate.outputs[3], gradient_texture.inputs[0])
    links.new(gradient_texture_1.outputs[1], clamp.inputs[0])
    links.new(mapping.outputs[0], gradient_texture_1.inputs[0])
    links.new(texture_coordinate.outputs[3], mapping.inputs[0])
    links.new(noise_texture.outputs[0], bump.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.3
    principled_bsdf.inputs[14].default_value = 0.5
    colorramp.color_ramp.interpolation = 'CONSTANT'
    colorramp.color_ramp.elements[0].color = [0.6, 0.25, 0.05, 1.0]
    colorramp.color_ramp.elements[1].position = 0.3
    colorramp.color_ramp.elements[1].color = [0.75, 0.45, 0.12, 1.0]
    colorramp.color_ramp.elements.new(0.6)
    colorramp.color_ramp.elements[2].color = [0.9, 0.75, 0.3, 1.0]
    multiply_add.inputs[1].default_value = 12.0
    multiply_add.operation = 'MULTIPLY_ADD'
    modulo.inputs[1].default_value = 0.083
    modulo.operation = 'MODULO'
    map_range.inputs[5].default_value = 24.0
    map_range.interpolation_type = 'STEPPED'
    gradient_texture.gradient_type = 'RADIAL'
    clamp.inputs[2].default_value = 0.4
    clamp.clamp_type = 'RANGE'
    gradient_texture_1.gradient_type = 'SPHERICAL'
    mapping.inputs[3].default_value = [0.9, 0.9, 0.9]
    bump.inputs[0].default_value = 0.1
    bump.inputs[1].default_value = 0.05
    noise_texture.inputs[2].default_value = 8.0

# covers: ShaderNodeTexMusgrave(MULTIFRACTAL 4D, W / Dimension / Lacunarity set), ShaderNodeTexNoise(4D, Distortion 5 set), ShaderNodeValToRGB(CONSTANT, 4 stops), ShaderNodeSeparateRGB, ShaderNodeCombineRGB, ShaderNodeMath(MULTIPLY), ShaderNodeTexWave(weave), ShaderNodeBump(Distance set), ShaderNodeMapping, ShaderNodeTexCoord(Generated), Principled Sheen 12
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    combine_rgb = nodes.new('ShaderNodeCombineRGB')
    separate_rgb = nodes.new('ShaderNodeSeparateRGB')
    colorramp = nodes.new('ShaderNodeValToRGB')
    multiply = nodes.new('ShaderNodeMath')
    musgrave_texture = nodes.new('ShaderNodeTexMusgrave')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    multiply_1 = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')
    wave_texture = nodes.new('ShaderNodeTexWave')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(combine_rgb.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(separate_rgb.outputs[0], combine_rgb.inputs[0])
    links.new(separate_rgb.outputs[1], combine_rgb.inputs[1])
    links.new(multiply_1.outputs[0], combine_rgb.inputs[2])
    links.new(colorramp.outputs[0], separate_rgb.inputs[0])
    links.new(multiply.outputs[0], colorramp.inputs[0])
    links.new(musgrave_texture.outputs[0], multiply.inputs[0])
    links.new(mapping.outputs[0], musgrave_texture.inputs[0])
    links.new(texture_coordinate.outputs[0], mapping.inputs[0])
    links.new(noise_texture.outputs[1], mapping.inputs[1])
    links.new(separate_rgb.outputs[2], multiply_1.inputs[0])
    links.new(wave_texture.outputs[1], bump.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.85
    principled_bsdf.inputs[12].default_value = 0.5
    colorramp.color_ramp.interpolation = 'CONSTANT'
    colorramp.color_ramp.elements[0].color = [0.04, 0.035, 0.025, 1.0]
    colorramp.color_ramp.elements[1].position = 0.3
    colorramp.color_ramp.elements[1].color = [0.08, 0.14, 0.05, 1.0]
    colorramp.color_ramp.elements.new(0.52)
    colorramp.color_ramp.elements[2].color = [0.18, 0.2, 0.1, 1.0]
    colorramp.color_ramp.elements.new(0.75)
    colorramp.color_ramp.elements[3].color = [0.3, 0.25, 0.15, 1.0]
    multiply.inputs[1].default_value = 0.35
    multiply.operation = 'MULTIPLY'
    musgrave_texture.inputs[1].default_value = 0.7
    musgrave_texture.inputs[2].default_value = 2.5
    musgrave_texture.inputs[3].default_value = 4.0
    musgrave_texture.inputs[4].default_value = 1.5
    musgrave_texture.inputs[5].default_value = 2.1
    musgrave_texture.musgrave_dimensions = '4D'
    musgrave_texture.musgrave_type = 'MULTIFRACTAL'
    noise_texture.inputs[1].default_value = 4.2
    noise_texture.inputs[2].default_value = 3.0
    noise_texture.inputs[5].default_value = 0.8
    noise_texture.noise_dimensions = '4D'
    multiply_1.inputs[1].default_value = 0.7
    multiply_1.operation = 'MULTIPLY'
    bump.inputs[0].default_value = 0.3
    bump.inputs[1].default_value = 0.01
    wave_texture.inputs[1].default_value = 60.0
    wave_texture.bands_direction = 'DIAGONAL'

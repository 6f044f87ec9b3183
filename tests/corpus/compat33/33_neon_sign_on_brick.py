# covers: Principled Emission 19 linked / Emission Strength 20 linked, ShaderNodeRGB(outputs[0].default_value), ShaderNodeValue(outputs[0].default_value), ShaderNodeEmission(Strength), ShaderNodeAddShader, ShaderNodeTexWave(RINGS Z, thin lines via ramp), ShaderNodeValToRGB(EASE), ShaderNodeMath(MULTIPLY), ShaderNodeMixRGB(MULTIPLY), ShaderNodeTexBrick, ShaderNodeLightPath(Transparent Depth 11)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    add_shader = nodes.new('ShaderNodeAddShader')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    brick_texture = nodes.new('ShaderNodeTexBrick')
    mix = nodes.new('ShaderNodeMixRGB')
    colorramp = nodes.new('ShaderNodeValToRGB')
    wave_texture = nodes.new('ShaderNodeTexWave')
    rgb = nodes.new('ShaderNodeRGB')
    multiply = nodes.new('ShaderNodeMath')
    value = nodes.new('ShaderNodeValue')
    emission = nodes.new('ShaderNodeEmission')
    subtract = nodes.new('ShaderNodeMath')
    light_path = nodes.new('ShaderNodeLightPath')

    # Create links to connect nodes
    links.new(add_shader.outputs[0], material_output.inputs[0])
    links.new(principled_bsdf.outputs[0], add_shader.inputs[0])
    links.new(emission.outputs[0], add_shader.inputs[1])
    links.new(brick_texture.outputs[0], principled_bsdf.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[19])
    links.new(multiply.outputs[0], principled_bsdf.inputs[20])
    links.new(colorramp.outputs[0], mix.inputs[1])
    links.new(rgb.outputs[0], mix.inputs[2])
    links.new(wave_texture.outputs[1], colorramp.inputs[0])
    links.new(colorramp.outputs[1], multiply.inputs[0])
    links.new(value.outputs[0], multiply.inputs[1])
    links.new(mix.outputs[0], emission.inputs[0])
    links.new(subtract.outputs[0], emission.inputs[1])
    links.new(light_path.outputs[11], subtract.inputs[1])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.9
    brick_texture.inputs[1].default_value = [0.12, 0.05, 0.04, 1.0]
    brick_texture.inputs[2].default_value = [0.08, 0.04, 0.035, 1.0]
    brick_texture.inputs[3].default_value = [0.15, 0.15, 0.15, 1.0]
    brick_texture.inputs[4].default_value = 6.0
    mix.inputs[0].default_value = 1.0
    mix.blend_type = 'MULTIPLY'
    colorramp.color_ramp.interpolation = 'EASE'
    colorramp.color_ramp.elements[0].position = 0.42
    colorramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 0.0]
    colorramp.color_ramp.elements[1].position = 0.5
    colorramp.color_ramp.elements.new(0.58)
    colorramp.color_ramp.elements[2].color = [0.0, 0.0, 0.0, 0.0]
    wave_texture.inputs[1].default_value = 1.5
    wave_texture.inputs[2].default_value = 1.5
    wave_texture.rings_direction = 'Z'
    wave_texture.wave_type = 'RINGS'
    rgb.outputs[0].default_value = [1.0, 0.05, 0.45, 1.0]
    multiply.operation = 'MULTIPLY'
    value.outputs[0].default_value = 4.0
    subtract.inputs[0].default_value = 0.6
    subtract.operation = 'SUBTRACT'

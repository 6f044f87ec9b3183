# covers: ShaderNodeTexWave(BANDS, Distortion linked), ShaderNodeTexNoise(Distortion 5 set), ShaderNodeTexBrick(planks), ShaderNodeMath(MULTIPLY), ShaderNodeMixRGB(MULTIPLY), ShaderNodeMapping(Scale), ShaderNodeTexCoord(Generated), ShaderNodeValToRGB(extra stops), ShaderNodeBump(Distance default 1.0), Principled Specular 7 / Clearcoat 14 / Clearcoat Roughness 15 / Clearcoat Normal 23 / Roughness 9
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
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    colorramp = nodes.new('ShaderNodeValToRGB')
    wave_texture = nodes.new('ShaderNodeTexWave')
    mapping = nodes.new('ShaderNodeMapping')
    multiply = nodes.new('ShaderNodeMath')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    bump = nodes.new('ShaderNodeBump')
    bump_1 = nodes.new('ShaderNodeBump')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(bump_1.outputs[0], principled_bsdf.inputs[23])
    links.new(brick_texture.outputs[0], mix.inputs[0])
    links.new(colorramp.outputs[0], mix.inputs[1])
    links.new(texture_coordinate.outputs[0], brick_texture.inputs[0])
    links.new(wave_texture.outputs[1], colorramp.inputs[0])
    links.new(mapping.outputs[0], wave_texture.inputs[0])
    links.new(multiply.outputs[0], wave_texture.inputs[2])
    links.new(texture_coordinate.outputs[0], mapping.inputs[0])
    links.new(noise_texture.outputs[0], multiply.inputs[0])
    links.new(mapping.outputs[0], noise_texture.inputs[0])
    links.new(wave_texture.outputs[1], bump.inputs[2])
    links.new(brick_texture.outputs[1], bump_1.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[7].default_value = 0.3
    principled_bsdf.inputs[9].default_value = 0.45
    principled_bsdf.inputs[14].default_value = 0.4
    principled_bsdf.inputs[15].default_value = 0.12
    mix.inputs[2].default_value = [0.05, 0.03, 0.02, 1.0]
    mix.blend_type = 'MULTIPLY'
    brick_texture.inputs[1].default_value = [1.0, 1.0, 1.0, 1.0]
    brick_texture.inputs[2].default_value = [0.85, 0.85, 0.85, 1.0]
    brick_texture.inputs[4].default_value = 2.0
    brick_texture.inputs[5].default_value = 0.005
    brick_texture.inputs[8].default_value = 2.0
    brick_texture.inputs[9].default_value = 0.4
    brick_texture.offset = 0.35
    colorramp.color_ramp.elements[0].color = [0.22, 0.1, 0.04, 1.0]
    colorramp.color_ramp.elements[1].position = 0.45
    colorramp.color_ramp.elements[1].color = [0.45, 0.24, 0.1, 1.0]
    colorramp.color_ramp.elements.new(1.0)
    colorramp.color_ramp.elements[2].color = [0.62, 0.38, 0.18, 1.0]
    wave_texture.inputs[1].default_value = 2.0
    wave_texture.inputs[3].default_value = 4.0
    wave_texture.inputs[4].default_value = 2.2
    wave_texture.bands_direction = 'Y'
    mapping.inputs[3].default_value = [0.4, 3.0, 1.0]
    multiply.inputs[1].default_value = 6.0
    multiply.operation = 'MULTIPLY'
    noise_texture.inputs[2].default_value = 3.0
    noise_texture.inputs[3].default_value = 5.0
    noise_texture.inputs[5].default_value = 2.5
    bump.inputs[0].default_value = 0.15
    bump_1.inputs[0].default_value = 0.3
    bump_1.invert = True

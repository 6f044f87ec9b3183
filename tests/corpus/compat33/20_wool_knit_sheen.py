# covers: Principled Sheen 12 / Sheen Tint 13 / Roughness 9 / Normal 22, ShaderNodeTexWave(BANDS SAW), ShaderNodeTexChecker, ShaderNodeMath(PINGPONG, MULTIPLY), ShaderNodeSeparateXYZ, ShaderNodeMixRGB(SOFT_LIGHT), ShaderNodeBump(Distance set), ShaderNodeTexCoord(UV), ShaderNodeMapping
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    mix = nodes.new('ShaderNodeMixRGB')
    wave_texture = nodes.new('ShaderNodeTexWave')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    pingpong = nodes.new('ShaderNodeMath')
    separate_xyz = nodes.new('ShaderNodeSeparateXYZ')
    checker_texture = nodes.new('ShaderNodeTexChecker')
    bump = nodes.new('ShaderNodeBump')
    multiply = nodes.new('ShaderNodeMath')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(wave_texture.outputs[1], mix.inputs[0])
    links.new(checker_texture.outputs[0], mix.inputs[1])
    links.new(mapping.outputs[0], wave_texture.inputs[0])
    links.new(pingpong.outputs[0], wave_texture.inputs[6])
    links.new(texture_coordinate.outputs[2], mapping.inputs[0])
    links.new(separate_xyz.outputs[0], pingpong.inputs[0])
    links.new(mapping.outputs[0], separate_xyz.inputs[0])
    links.new(mapping.outputs[0], checker_texture.inputs[0])
    links.new(multiply.outputs[0], bump.inputs[2])
    links.new(wave_texture.outputs[1], multiply.inputs[0])
    links.new(checker_texture.outputs[1], multiply.inputs[1])

    # Set parameters for each node
    principled_bsdf.inputs[7].default_value = 0.25
    principled_bsdf.inputs[9].default_value = 0.9
    principled_bsdf.inputs[12].default_value = 1.0
    principled_bsdf.inputs[13].default_value = 0.8
    mix.inputs[2].default_value = [0.9, 0.85, 0.75, 1.0]
    mix.blend_type = 'SOFT_LIGHT'
    wave_texture.inputs[1].default_value = 10.0
    wave_texture.inputs[3].default_value = 1.0
    wave_texture.bands_direction = 'Y'
    wave_texture.wave_profile = 'SAW'
    mapping.inputs[3].default_value = [3.0, 3.0, 1.0]
    pingpong.inputs[1].default_value = 0.1
    pingpong.operation = 'PINGPONG'
    checker_texture.inputs[1].default_value = [0.55, 0.08, 0.06, 1.0]
    checker_texture.inputs[2].default_value = [0.75, 0.7, 0.6, 1.0]
    checker_texture.inputs[3].default_value = 2.0
    bump.inputs[0].default_value = 0.6
    bump.inputs[1].default_value = 0.05
    multiply.operation = 'MULTIPLY'

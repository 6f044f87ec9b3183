# covers: ShaderNodeBsdfDiffuse(Roughness), ShaderNodeBsdfGlossy(BECKMANN), ShaderNodeMixShader, ShaderNodeTexChecker(Fac mask), ShaderNodeTexWave(BANDS X and Y), ShaderNodeMixRGB(MIX), ShaderNodeMath(ABSOLUTE, SUBTRACT, MULTIPLY), ShaderNodeValToRGB, ShaderNodeBump(Distance set), ShaderNodeMapping(Scale), ShaderNodeTexCoord(UV)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    colorramp = nodes.new('ShaderNodeValToRGB')
    mix = nodes.new('ShaderNodeMixRGB')
    checker_texture = nodes.new('ShaderNodeTexChecker')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    wave_texture = nodes.new('ShaderNodeTexWave')
    wave_texture_1 = nodes.new('ShaderNodeTexWave')
    bump = nodes.new('ShaderNodeBump')
    absolute = nodes.new('ShaderNodeMath')
    subtract = nodes.new('ShaderNodeMath')
    glossy_bsdf = nodes.new('ShaderNodeBsdfGlossy')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(glossy_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(colorramp.outputs[0], diffuse_bsdf.inputs[0])
    links.new(bump.outputs[0], diffuse_bsdf.inputs[2])
    links.new(mix.outputs[0], colorramp.inputs[0])
    links.new(checker_texture.outputs[1], mix.inputs[0])
    links.new(wave_texture.outputs[0], mix.inputs[1])
    links.new(wave_texture_1.outputs[0], mix.inputs[2])
    links.new(mapping.outputs[0], checker_texture.inputs[0])
    links.new(texture_coordinate.outputs[2], mapping.inputs[0])
    links.new(mapping.outputs[0], wave_texture.inputs[0])
    links.new(mapping.outputs[0], wave_texture_1.inputs[0])
    links.new(absolute.outputs[0], bump.inputs[2])
    links.new(subtract.outputs[0], absolute.inputs[0])
    links.new(mix.outputs[0], subtract.inputs[0])
    links.new(bump.outputs[0], glossy_bsdf.inputs[2])

    # Set parameters for each node
    mix_shader.inputs[0].default_value = 0.15
    diffuse_bsdf.inputs[1].default_value = 0.8
    colorramp.color_ramp.elements[0].color = [0.2, 0.1, 0.03, 1.0]
    colorramp.color_ramp.elements[1].color = [0.75, 0.55, 0.3, 1.0]
    checker_texture.inputs[3].default_value = 2.0
    mapping.inputs[3].default_value = [4.0, 4.0, 1.0]
    wave_texture.inputs[1].default_value = 3.0
    wave_texture.inputs[3].default_value = 6.0
    wave_texture_1.inputs[1].default_value = 3.0
    wave_texture_1.inputs[3].default_value = 6.0
    wave_texture_1.bands_direction = 'Y'
    bump.inputs[0].default_value = 0.5
    bump.inputs[1].default_value = 0.1
    absolute.operation = 'ABSOLUTE'
    subtract.operation = 'SUBTRACT'
    glossy_bsdf.inputs[1].default_value = 0.4
    glossy_bsdf.distribution = 'BECKMANN'

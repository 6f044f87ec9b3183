# covers: ShaderNodeMix(3.4 Mix node: data_type RGBA inputs Factor 0 / A 6 set / B 7 linked, Result output 2; data_type FLOAT inputs 0 / 2 / 3, Result output 0), ShaderNodeTexNoise(Distortion 5 set), ShaderNodeValToRGB(CONSTANT), ShaderNodeTexMusgrave(FBM 4D W), ShaderNodeBump, Principled Metallic 6 / Roughness 9 linked
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    mix = nodes.new('ShaderNodeMix')
    colorramp = nodes.new('ShaderNodeValToRGB')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    colorramp_1 = nodes.new('ShaderNodeValToRGB')
    musgrave_texture = nodes.new('ShaderNodeTexMusgrave')
    mix_1 = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[2], principled_bsdf.inputs[0])
    links.new(colorramp.outputs[1], principled_bsdf.inputs[6])
    links.new(mix_1.outputs[0], principled_bsdf.inputs[9])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(colorramp.outputs[1], mix.inputs[0])
    links.new(colorramp_1.outputs[0], mix.inputs[7])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(musgrave_texture.outputs[0], colorramp_1.inputs[0])
    links.new(colorramp.outputs[1], mix_1.inputs[0])
    links.new(colorramp.outputs[1], bump.inputs[2])

    # Set parameters for each node
    mix.inputs[6].default_value = [0.04, 0.22, 0.12, 1.0]
    mix.data_type = 'RGBA'
    colorramp.color_ramp.interpolation = 'CONSTANT'
    colorramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 0.0]
    colorramp.color_ramp.elements[1].position = 0.54
    noise_texture.inputs[2].default_value = 4.0
    noise_texture.inputs[3].default_value = 12.0
    noise_texture.inputs[4].default_value = 0.68
    noise_texture.inputs[5].default_value = 0.4
    colorramp_1.color_ramp.elements[0].color = [0.3, 0.3, 0.32, 1.0]
    colorramp_1.color_ramp.elements[1].color = [0.75, 0.75, 0.77, 1.0]
    musgrave_texture.inputs[1].default_value = 1.3
    musgrave_texture.inputs[2].default_value = 40.0
    musgrave_texture.inputs[3].default_value = 3.0
    musgrave_texture.musgrave_dimensions = '4D'
    mix_1.inputs[2].default_value = 0.45
    mix_1.inputs[3].default_value = 0.28
    bump.inputs[0].default_value = 0.5
    bump.inputs[1].default_value = 0.02
    bump.invert = True

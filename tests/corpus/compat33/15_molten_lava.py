# covers: ShaderNodeBlackbody(Temperature 1500 K default implicit), ShaderNodeEmission(Strength), ShaderNodeTexMusgrave(HYBRID_MULTIFRACTAL 3D, Offset/Gain/Lacunarity set), ShaderNodeTexNoise(Distortion 5 linked), ShaderNodeValToRGB(EASE), ShaderNodeMixShader, ShaderNodeBsdfDiffuse, ShaderNodeBump (acyclic)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    colorramp = nodes.new('ShaderNodeValToRGB')
    musgrave_texture = nodes.new('ShaderNodeTexMusgrave')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    bump = nodes.new('ShaderNodeBump')
    emission = nodes.new('ShaderNodeEmission')
    blackbody = nodes.new('ShaderNodeBlackbody')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(colorramp.outputs[1], mix_shader.inputs[0])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(emission.outputs[0], mix_shader.inputs[2])
    links.new(musgrave_texture.outputs[0], colorramp.inputs[0])
    links.new(noise_texture.outputs[1], musgrave_texture.inputs[0])
    links.new(bump.outputs[0], diffuse_bsdf.inputs[2])
    links.new(musgrave_texture.outputs[0], bump.inputs[2])
    links.new(blackbody.outputs[0], emission.inputs[0])

    # Set parameters for each node
    colorramp.color_ramp.interpolation = 'EASE'
    colorramp.color_ramp.elements[0].position = 0.05
    colorramp.color_ramp.elements[1].position = 0.22
    colorramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 0.0]
    musgrave_texture.inputs[2].default_value = 4.0
    musgrave_texture.inputs[3].default_value = 8.0
    musgrave_texture.inputs[5].default_value = 2.2
    musgrave_texture.inputs[6].default_value = 0.3
    musgrave_texture.inputs[7].default_value = 1.4
    musgrave_texture.musgrave_type = 'HYBRID_MULTIFRACTAL'
    noise_texture.inputs[2].default_value = 1.5
    noise_texture.inputs[3].default_value = 3.0
    diffuse_bsdf.inputs[0].default_value = [0.03, 0.025, 0.022, 1.0]
    diffuse_bsdf.inputs[1].default_value = 0.8
    bump.inputs[0].default_value = 0.5
    emission.inputs[1].default_value = 1.2

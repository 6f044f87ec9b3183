# covers: ShaderNodeTexMusgrave(RIDGED_MULTIFRACTAL 3D, Offset / Gain set), ShaderNodeTexNoise(Distortion 5 linked), ShaderNodeMixRGB(LINEAR_LIGHT, MIX), ShaderNodeValToRGB, ShaderNodeNewGeometry(Normal), ShaderNodeSeparateXYZ, ShaderNodeBump(Distance default 1.0), ShaderNodeTexCoord(Object), Principled Sheen 12 / Roughness 9
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    mix = nodes.new('ShaderNodeMixRGB')
    colorramp = nodes.new('ShaderNodeValToRGB')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    musgrave_texture = nodes.new('ShaderNodeTexMusgrave')
    mix_1 = nodes.new('ShaderNodeMixRGB')
    separate_xyz = nodes.new('ShaderNodeSeparateXYZ')
    geometry = nodes.new('ShaderNodeNewGeometry')
    colorramp_1 = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(colorramp.outputs[0], mix.inputs[0])
    links.new(mix_1.outputs[0], mix.inputs[1])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(texture_coordinate.outputs[3], noise_texture.inputs[0])
    links.new(musgrave_texture.outputs[0], noise_texture.inputs[5])
    links.new(texture_coordinate.outputs[3], musgrave_texture.inputs[0])
    links.new(separate_xyz.outputs[2], mix_1.inputs[0])
    links.new(colorramp_1.outputs[0], mix_1.inputs[1])
    links.new(geometry.outputs[1], separate_xyz.inputs[0])
    links.new(musgrave_texture.outputs[0], colorramp_1.inputs[0])
    links.new(musgrave_texture.outputs[0], bump.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.9
    principled_bsdf.inputs[12].default_value = 0.4
    mix.inputs[2].default_value = [0.05, 0.1, 0.02, 1.0]
    colorramp.color_ramp.elements[0].position = 0.45
    colorramp.color_ramp.elements[1].position = 0.6
    noise_texture.inputs[2].default_value = 6.0
    noise_texture.inputs[3].default_value = 8.0
    musgrave_texture.inputs[2].default_value = 3.0
    musgrave_texture.inputs[3].default_value = 8.0
    musgrave_texture.inputs[6].default_value = 1.1
    musgrave_texture.inputs[7].default_value = 2.2
    musgrave_texture.musgrave_type = 'RIDGED_MULTIFRACTAL'
    mix_1.inputs[2].default_value = [0.45, 0.45, 0.43, 1.0]
    mix_1.blend_type = 'LINEAR_LIGHT'
    colorramp_1.color_ramp.elements[0].color = [0.1, 0.1, 0.1, 1.0]
    colorramp_1.color_ramp.elements[1].color = [0.5, 0.48, 0.45, 1.0]
    bump.inputs[0].default_value = 0.12

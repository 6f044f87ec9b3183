# covers: ShaderNodeTexMusgrave(FBM 3D, Detail/Dimension/Lacunarity set), ShaderNodeTexNoise(Distortion 5 linked), ShaderNodeValToRGB(CONSTANT), ShaderNodeMixRGB(MIX, Fac from ramp Alpha output 1), ShaderNodeMath(SUBTRACT), ShaderNodeTexCoord(Object), ShaderNodeMapRange, ShaderNodeBump(Distance default 1.0), Principled Metallic 6 / Roughness 9 linked / Normal 22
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
    musgrave_texture = nodes.new('ShaderNodeTexMusgrave')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    colorramp_1 = nodes.new('ShaderNodeValToRGB')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    subtract = nodes.new('ShaderNodeMath')
    map_range = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(subtract.outputs[0], principled_bsdf.inputs[6])
    links.new(map_range.outputs[0], principled_bsdf.inputs[9])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(colorramp.outputs[1], mix.inputs[0])
    links.new(colorramp_1.outputs[0], mix.inputs[2])
    links.new(musgrave_texture.outputs[0], colorramp.inputs[0])
    links.new(texture_coordinate.outputs[3], musgrave_texture.inputs[0])
    links.new(noise_texture.outputs[0], colorramp_1.inputs[0])
    links.new(texture_coordinate.outputs[3], noise_texture.inputs[0])
    links.new(musgrave_texture.outputs[0], noise_texture.inputs[5])
    links.new(colorramp.outputs[1], subtract.inputs[1])
    links.new(colorramp.outputs[1], map_range.inputs[0])
    links.new(musgrave_texture.outputs[0], bump.inputs[2])

    # Set parameters for each node
    mix.inputs[1].default_value = [0.3, 0.3, 0.32, 1.0]
    colorramp.color_ramp.interpolation = 'CONSTANT'
    colorramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 0.0]
    colorramp.color_ramp.elements[1].position = 0.08
    colorramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 0.6]
    colorramp.color_ramp.elements.new(0.35)
    colorramp.color_ramp.elements[2].color = [1.0, 1.0, 1.0, 1.0]
    musgrave_texture.inputs[2].default_value = 3.0
    musgrave_texture.inputs[3].default_value = 10.0
    musgrave_texture.inputs[4].default_value = 1.2
    musgrave_texture.inputs[5].default_value = 2.4
    colorramp_1.color_ramp.elements[0].color = [0.18, 0.05, 0.015, 1.0]
    colorramp_1.color_ramp.elements[1].position = 0.5
    colorramp_1.color_ramp.elements[1].color = [0.35, 0.1, 0.03, 1.0]
    colorramp_1.color_ramp.elements.new(1.0)
    colorramp_1.color_ramp.elements[2].color = [0.55, 0.22, 0.06, 1.0]
    noise_texture.inputs[2].default_value = 9.0
    noise_texture.inputs[3].default_value = 4.0
    subtract.inputs[0].default_value = 1.0
    subtract.operation = 'SUBTRACT'
    map_range.inputs[3].default_value = 0.25
    map_range.inputs[4].default_value = 0.9
    bump.inputs[0].default_value = 0.25

# covers: ShaderNodeAmbientOcclusion(Color + AO outputs, Distance), ShaderNodeBevel(Radius) -> ShaderNodeBump Normal 3 linked, ShaderNodeNewGeometry(Position), ShaderNodeTexMusgrave(MULTIFRACTAL 3D, Detail/Dimension/Lacunarity), ShaderNodeTexNoise, ShaderNodeValToRGB, ShaderNodeMixRGB(MULTIPLY), ShaderNodeMath(MULTIPLY), Principled Normal 22
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    ambient_occlusion = nodes.new('ShaderNodeAmbientOcclusion')
    mix = nodes.new('ShaderNodeMixRGB')
    colorramp = nodes.new('ShaderNodeValToRGB')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    geometry = nodes.new('ShaderNodeNewGeometry')
    musgrave_texture = nodes.new('ShaderNodeTexMusgrave')
    multiply = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')
    bevel = nodes.new('ShaderNodeBevel')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(ambient_occlusion.outputs[0], principled_bsdf.inputs[0])
    links.new(multiply.outputs[0], principled_bsdf.inputs[9])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(mix.outputs[0], ambient_occlusion.inputs[0])
    links.new(colorramp.outputs[0], mix.inputs[1])
    links.new(musgrave_texture.outputs[0], mix.inputs[2])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(geometry.outputs[0], noise_texture.inputs[0])
    links.new(geometry.outputs[0], musgrave_texture.inputs[0])
    links.new(ambient_occlusion.outputs[1], multiply.inputs[0])
    links.new(noise_texture.outputs[0], multiply.inputs[1])
    links.new(musgrave_texture.outputs[0], bump.inputs[2])
    links.new(bevel.outputs[0], bump.inputs[3])

    # Set parameters for each node
    ambient_occlusion.inputs[1].default_value = 0.5
    mix.inputs[0].default_value = 0.4
    mix.blend_type = 'MULTIPLY'
    colorramp.color_ramp.elements[0].color = [0.22, 0.21, 0.2, 1.0]
    colorramp.color_ramp.elements[1].color = [0.6, 0.58, 0.55, 1.0]
    noise_texture.inputs[2].default_value = 6.0
    noise_texture.inputs[3].default_value = 12.0
    noise_texture.inputs[4].default_value = 0.7
    musgrave_texture.inputs[2].default_value = 8.0
    musgrave_texture.inputs[3].default_value = 7.0
    musgrave_texture.inputs[4].default_value = 0.6
    musgrave_texture.inputs[5].default_value = 2.6
    musgrave_texture.musgrave_type = 'MULTIFRACTAL'
    multiply.operation = 'MULTIPLY'
    bump.inputs[0].default_value = 0.35
    bump.inputs[1].default_value = 0.1
    bevel.inputs[0].default_value = 0.02

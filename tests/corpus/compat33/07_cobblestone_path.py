# covers: ShaderNodeTexVoronoi(SMOOTH_F1, Smoothness 3 set, Color + Distance outputs), ShaderNodeHueSaturation, ShaderNodeValToRGB, ShaderNodeMixRGB(MIX), ShaderNodeTexNoise, ShaderNodeBump(Distance set), ShaderNodeMapping, ShaderNodeTexCoord(Generated), Principled Roughness 9 / Normal 22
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
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    hue_saturation_value = nodes.new('ShaderNodeHueSaturation')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    bump = nodes.new('ShaderNodeBump')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(colorramp.outputs[0], mix.inputs[0])
    links.new(hue_saturation_value.outputs[0], mix.inputs[2])
    links.new(voronoi_texture.outputs[0], colorramp.inputs[0])
    links.new(mapping.outputs[0], voronoi_texture.inputs[0])
    links.new(texture_coordinate.outputs[0], mapping.inputs[0])
    links.new(noise_texture.outputs[0], hue_saturation_value.inputs[2])
    links.new(voronoi_texture.outputs[1], hue_saturation_value.inputs[4])
    links.new(colorramp.outputs[0], bump.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.8
    mix.inputs[1].default_value = [0.12, 0.11, 0.1, 1.0]
    colorramp.color_ramp.elements[0].position = 0.5
    colorramp.color_ramp.elements[0].color = [1.0, 1.0, 1.0, 1.0]
    colorramp.color_ramp.elements[1].position = 0.62
    colorramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    voronoi_texture.inputs[2].default_value = 7.0
    voronoi_texture.inputs[3].default_value = 0.35
    voronoi_texture.inputs[5].default_value = 0.85
    voronoi_texture.feature = 'SMOOTH_F1'
    mapping.inputs[3].default_value = [1.0, 1.3, 1.0]
    hue_saturation_value.inputs[1].default_value = 0.15
    noise_texture.inputs[2].default_value = 9.0
    noise_texture.inputs[3].default_value = 3.0
    bump.inputs[0].default_value = 0.7
    bump.inputs[1].default_value = 0.08

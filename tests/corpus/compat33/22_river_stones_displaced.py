# covers: ShaderNodeDisplacement(Scale default 1.0 implicit, Midlevel set, Height linked) -> Material Output Displacement 2, ShaderNodeTexVoronoi(F1 + F2, Randomness, Color output), ShaderNodeMath(SUBTRACT, POWER), ShaderNodeTexNoise, ShaderNodeMixRGB(MULTIPLY), ShaderNodeHueSaturation, ShaderNodeValToRGB, Principled Specular 7
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    mix = nodes.new('ShaderNodeMixRGB')
    hue_saturation_value = nodes.new('ShaderNodeHueSaturation')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    colorramp = nodes.new('ShaderNodeValToRGB')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    displacement = nodes.new('ShaderNodeDisplacement')
    power = nodes.new('ShaderNodeMath')
    subtract = nodes.new('ShaderNodeMath')
    voronoi_texture_1 = nodes.new('ShaderNodeTexVoronoi')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(displacement.outputs[0], material_output.inputs[2])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(hue_saturation_value.outputs[0], mix.inputs[1])
    links.new(colorramp.outputs[0], mix.inputs[2])
    links.new(voronoi_texture.outputs[1], hue_saturation_value.inputs[4])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(power.outputs[0], displacement.inputs[0])
    links.new(subtract.outputs[0], power.inputs[0])
    links.new(voronoi_texture_1.outputs[0], subtract.inputs[0])
    links.new(voronoi_texture.outputs[0], subtract.inputs[1])

    # Set parameters for each node
    principled_bsdf.inputs[7].default_value = 0.35
    principled_bsdf.inputs[9].default_value = 0.6
    mix.inputs[0].default_value = 0.85
    mix.blend_type = 'MULTIPLY'
    hue_saturation_value.inputs[1].default_value = 0.2
    hue_saturation_value.inputs[2].default_value = 0.9
    voronoi_texture.inputs[2].default_value = 6.0
    voronoi_texture.inputs[5].default_value = 0.9
    colorramp.color_ramp.elements[0].color = [0.25, 0.24, 0.22, 1.0]
    colorramp.color_ramp.elements[1].color = [0.7, 0.68, 0.62, 1.0]
    noise_texture.inputs[2].default_value = 15.0
    noise_texture.inputs[3].default_value = 4.0
    displacement.inputs[1].default_value = 0.2
    power.inputs[1].default_value = 0.4
    power.operation = 'POWER'
    subtract.operation = 'SUBTRACT'
    voronoi_texture_1.inputs[2].default_value = 6.0
    voronoi_texture_1.inputs[5].default_value = 0.9
    voronoi_texture_1.feature = 'F2'

# covers: ShaderNodeBsdfGlass(GGX, Color/Roughness/IOR), ShaderNodeEmission(Strength), ShaderNodeAddShader, ShaderNodeMixShader, ShaderNodeBsdfDiffuse, ShaderNodeTexVoronoi(Color output, F1), ShaderNodeTexVoronoi(DISTANCE_TO_EDGE), ShaderNodeValToRGB(CONSTANT), ShaderNodeHueSaturation
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    colorramp = nodes.new('ShaderNodeValToRGB')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    add_shader = nodes.new('ShaderNodeAddShader')
    glass_bsdf = nodes.new('ShaderNodeBsdfGlass')
    hue_saturation_value = nodes.new('ShaderNodeHueSaturation')
    voronoi_texture_1 = nodes.new('ShaderNodeTexVoronoi')
    emission = nodes.new('ShaderNodeEmission')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(colorramp.outputs[0], mix_shader.inputs[0])
    links.new(add_shader.outputs[0], mix_shader.inputs[1])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(voronoi_texture.outputs[0], colorramp.inputs[0])
    links.new(glass_bsdf.outputs[0], add_shader.inputs[0])
    links.new(emission.outputs[0], add_shader.inputs[1])
    links.new(hue_saturation_value.outputs[0], glass_bsdf.inputs[0])
    links.new(voronoi_texture_1.outputs[1], hue_saturation_value.inputs[4])
    links.new(hue_saturation_value.outputs[0], emission.inputs[0])

    # Set parameters for each node
    colorramp.color_ramp.interpolation = 'CONSTANT'
    colorramp.color_ramp.elements[0].color = [1.0, 1.0, 1.0, 1.0]
    colorramp.color_ramp.elements[1].position = 0.04
    colorramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    voronoi_texture.inputs[2].default_value = 4.0
    voronoi_texture.feature = 'DISTANCE_TO_EDGE'
    glass_bsdf.inputs[1].default_value = 0.08
    glass_bsdf.inputs[2].default_value = 1.52
    glass_bsdf.distribution = 'GGX'
    hue_saturation_value.inputs[1].default_value = 1.6
    hue_saturation_value.inputs[2].default_value = 1.2
    voronoi_texture_1.inputs[2].default_value = 4.0
    emission.inputs[1].default_value = 1.5
    diffuse_bsdf.inputs[0].default_value = [0.04, 0.04, 0.045, 1.0]

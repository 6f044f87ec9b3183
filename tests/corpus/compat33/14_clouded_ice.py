# covers: ShaderNodeVolumeScatter(Color/Density/Anisotropy) -> Material Output Volume 1, Principled Transmission 17 / Transmission Roughness 18 / IOR 16 / Roughness 9, ShaderNodeTexVoronoi(F2), ShaderNodeTexNoise(4D, W set), ShaderNodeValToRGB, ShaderNodeBump(chained Normal 3 linked)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    colorramp = nodes.new('ShaderNodeValToRGB')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    bump = nodes.new('ShaderNodeBump')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    bump_1 = nodes.new('ShaderNodeBump')
    volume_scatter = nodes.new('ShaderNodeVolumeScatter')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(volume_scatter.outputs[0], material_output.inputs[1])
    links.new(colorramp.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(voronoi_texture.outputs[0], bump.inputs[2])
    links.new(bump_1.outputs[0], bump.inputs[3])
    links.new(noise_texture.outputs[0], bump_1.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.1
    principled_bsdf.inputs[16].default_value = 1.31
    principled_bsdf.inputs[17].default_value = 0.3
    principled_bsdf.inputs[18].default_value = 0.3
    colorramp.color_ramp.elements[0].position = 0.35
    colorramp.color_ramp.elements[0].color = [0.12, 0.3, 0.45, 1.0]
    colorramp.color_ramp.elements[1].position = 0.65
    colorramp.color_ramp.elements[1].color = [0.9, 0.95, 1.0, 1.0]
    noise_texture.inputs[1].default_value = 2.7
    noise_texture.inputs[2].default_value = 4.0
    noise_texture.inputs[3].default_value = 7.0
    noise_texture.noise_dimensions = '4D'
    bump.inputs[0].default_value = 0.6
    bump.inputs[1].default_value = 0.1
    voronoi_texture.feature = 'F2'
    bump_1.inputs[0].default_value = 0.2
    bump_1.inputs[1].default_value = 0.1
    volume_scatter.inputs[0].default_value = [0.7, 0.85, 1.0, 1.0]
    volume_scatter.inputs[1].default_value = 0.4
    volume_scatter.inputs[2].default_value = 0.3

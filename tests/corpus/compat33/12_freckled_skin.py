# covers: ShaderNodeSubsurfaceScattering(RANDOM_WALK_FIXED_RADIUS, Color 0 / Scale 1 / Radius 2 / IOR 3 / Anisotropy 4 / Normal 5 by index), ShaderNodeBsdfGlossy, ShaderNodeMixShader, ShaderNodeTexVoronoi(Randomness 5), ShaderNodeTexNoise, ShaderNodeValToRGB, ShaderNodeMixRGB(DARKEN), ShaderNodeBump(Distance set)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    subsurface_scattering = nodes.new('ShaderNodeSubsurfaceScattering')
    mix = nodes.new('ShaderNodeMixRGB')
    colorramp = nodes.new('ShaderNodeValToRGB')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    colorramp_1 = nodes.new('ShaderNodeValToRGB')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    bump = nodes.new('ShaderNodeBump')
    glossy_bsdf = nodes.new('ShaderNodeBsdfGlossy')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(subsurface_scattering.outputs[0], mix_shader.inputs[1])
    links.new(glossy_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(mix.outputs[0], subsurface_scattering.inputs[0])
    links.new(bump.outputs[0], subsurface_scattering.inputs[5])
    links.new(colorramp.outputs[0], mix.inputs[1])
    links.new(colorramp_1.outputs[0], mix.inputs[2])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(voronoi_texture.outputs[0], colorramp_1.inputs[0])
    links.new(voronoi_texture.outputs[0], bump.inputs[2])
    links.new(bump.outputs[0], glossy_bsdf.inputs[2])

    # Set parameters for each node
    mix_shader.inputs[0].default_value = 0.12
    subsurface_scattering.inputs[1].default_value = 0.08
    subsurface_scattering.inputs[2].default_value = [1.0, 0.35, 0.2]
    subsurface_scattering.inputs[3].default_value = 1.38
    subsurface_scattering.inputs[4].default_value = 0.8
    subsurface_scattering.falloff = 'RANDOM_WALK_FIXED_RADIUS'
    mix.inputs[0].default_value = 0.8
    mix.blend_type = 'DARKEN'
    colorramp.color_ramp.elements[0].color = [0.6, 0.36, 0.27, 1.0]
    colorramp.color_ramp.elements[1].color = [0.8, 0.55, 0.45, 1.0]
    noise_texture.inputs[2].default_value = 3.0
    noise_texture.inputs[3].default_value = 4.0
    colorramp_1.color_ramp.elements[0].color = [0.35, 0.17, 0.08, 1.0]
    colorramp_1.color_ramp.elements[1].position = 0.12
    voronoi_texture.inputs[2].default_value = 40.0
    voronoi_texture.inputs[5].default_value = 0.7
    bump.inputs[0].default_value = 0.25
    bump.inputs[1].default_value = 0.01
    bump.invert = True
    glossy_bsdf.inputs[1].default_value = 0.35

# covers: ShaderNodeTexVoronoi(MINKOWSKI, Exponent 4 set, 2D), ShaderNodeBsdfGlossy(GGX, Normal 2 linked), ShaderNodeBsdfDiffuse, ShaderNodeFresnel(IOR default implicit), ShaderNodeMixShader, ShaderNodeBump(Distance set), ShaderNodeTexNoise, ShaderNodeMixRGB(MIX)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    fresnel = nodes.new('ShaderNodeFresnel')
    bump = nodes.new('ShaderNodeBump')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    mix = nodes.new('ShaderNodeMixRGB')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    glossy_bsdf = nodes.new('ShaderNodeBsdfGlossy')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(fresnel.outputs[0], mix_shader.inputs[0])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(glossy_bsdf.outputs[0], mix_shader.inputs[2])
    links.new(bump.outputs[0], fresnel.inputs[1])
    links.new(voronoi_texture.outputs[0], bump.inputs[2])
    links.new(mix.outputs[0], diffuse_bsdf.inputs[0])
    links.new(bump.outputs[0], diffuse_bsdf.inputs[2])
    links.new(noise_texture.outputs[0], mix.inputs[0])
    links.new(mix.outputs[0], glossy_bsdf.inputs[0])
    links.new(bump.outputs[0], glossy_bsdf.inputs[2])

    # Set parameters for each node
    bump.inputs[0].default_value = 0.5
    bump.inputs[1].default_value = 0.1
    bump.invert = True
    voronoi_texture.inputs[2].default_value = 9.0
    voronoi_texture.inputs[4].default_value = 1.4
    voronoi_texture.distance = 'MINKOWSKI'
    voronoi_texture.voronoi_dimensions = '2D'
    diffuse_bsdf.inputs[1].default_value = 0.3
    mix.inputs[1].default_value = [0.55, 0.2, 0.08, 1.0]
    mix.inputs[2].default_value = [0.8, 0.4, 0.2, 1.0]
    noise_texture.inputs[2].default_value = 3.0
    noise_texture.inputs[3].default_value = 6.0
    noise_texture.inputs[4].default_value = 0.65
    glossy_bsdf.inputs[1].default_value = 0.35

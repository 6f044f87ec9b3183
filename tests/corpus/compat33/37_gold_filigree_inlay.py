# covers: ShaderNodeBsdfGlossy(ASHIKHMIN_SHIRLEY), ShaderNodeBsdfAnisotropic(MULTI_GGX, Anisotropy 2), ShaderNodeBsdfDiffuse(Roughness linked), ShaderNodeMixShader x2, ShaderNodeTexMagic(Fac), ShaderNodeTexVoronoi(F1 Distance, CHEBYCHEV), ShaderNodeMath(SNAP, WRAP), ShaderNodeValToRGB(CONSTANT), ShaderNodeLayerWeight(Facing)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    mix_shader = nodes.new('ShaderNodeMixShader')
    colorramp = nodes.new('ShaderNodeValToRGB')
    wrap = nodes.new('ShaderNodeMath')
    magic_texture = nodes.new('ShaderNodeTexMagic')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    snap = nodes.new('ShaderNodeMath')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')
    mix_shader_1 = nodes.new('ShaderNodeMixShader')
    layer_weight = nodes.new('ShaderNodeLayerWeight')
    glossy_bsdf = nodes.new('ShaderNodeBsdfGlossy')
    anisotropic_bsdf = nodes.new('ShaderNodeBsdfAnisotropic')

    # Create links to connect nodes
    links.new(mix_shader.outputs[0], material_output.inputs[0])
    links.new(colorramp.outputs[0], mix_shader.inputs[0])
    links.new(diffuse_bsdf.outputs[0], mix_shader.inputs[1])
    links.new(mix_shader_1.outputs[0], mix_shader.inputs[2])
    links.new(wrap.outputs[0], colorramp.inputs[0])
    links.new(magic_texture.outputs[1], wrap.inputs[0])
    links.new(snap.outputs[0], diffuse_bsdf.inputs[1])
    links.new(voronoi_texture.outputs[0], snap.inputs[0])
    links.new(layer_weight.outputs[1], mix_shader_1.inputs[0])
    links.new(glossy_bsdf.outputs[0], mix_shader_1.inputs[1])
    links.new(anisotropic_bsdf.outputs[0], mix_shader_1.inputs[2])

    # Set parameters for each node
    colorramp.color_ramp.interpolation = 'CONSTANT'
    colorramp.color_ramp.elements[1].position = 0.18
    wrap.inputs[1].default_value = 0.35
    wrap.inputs[2].default_value = 0.0
    wrap.operation = 'WRAP'
    magic_texture.inputs[1].default_value = 3.0
    magic_texture.inputs[2].default_value = 2.5
    magic_texture.turbulence_depth = 3
    diffuse_bsdf.inputs[0].default_value = [0.08, 0.035, 0.015, 1.0]
    snap.inputs[1].default_value = 0.25
    snap.operation = 'SNAP'
    voronoi_texture.inputs[2].default_value = 10.0
    voronoi_texture.distance = 'CHEBYCHEV'
    layer_weight.inputs[0].default_value = 0.3
    glossy_bsdf.inputs[0].default_value = [1.0, 0.75, 0.3, 1.0]
    glossy_bsdf.inputs[1].default_value = 0.2
    glossy_bsdf.distribution = 'ASHIKHMIN_SHIRLEY'
    anisotropic_bsdf.inputs[0].default_value = [0.95, 0.6, 0.2, 1.0]
    anisotropic_bsdf.inputs[1].default_value = 0.3
    anisotropic_bsdf.inputs[2].default_value = 0.7
    anisotropic_bsdf.distribution = 'MULTI_GGX'

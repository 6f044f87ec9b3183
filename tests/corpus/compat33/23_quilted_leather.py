# covers: ShaderNodeVectorDisplacement(Vector linked, Midlevel set, Scale default) -> Material Output Displacement 2, ShaderNodeCombineXYZ, ShaderNodeSeparateXYZ, ShaderNodeTexVoronoi(Distance output), ShaderNodeTexNoise, ShaderNodeMath(MULTIPLY), ShaderNodeValToRGB, ShaderNodeBump(Distance set), Principled Roughness 9 / Specular 7 / Normal 22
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
    vector_displacement = nodes.new('ShaderNodeVectorDisplacement')
    combine_xyz = nodes.new('ShaderNodeCombineXYZ')
    separate_xyz = nodes.new('ShaderNodeSeparateXYZ')
    multiply = nodes.new('ShaderNodeMath')
    voronoi_texture = nodes.new('ShaderNodeTexVoronoi')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(vector_displacement.outputs[0], material_output.inputs[2])
    links.new(colorramp.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(noise_texture.outputs[0], colorramp.inputs[0])
    links.new(noise_texture.outputs[0], bump.inputs[2])
    links.new(combine_xyz.outputs[0], vector_displacement.inputs[0])
    links.new(separate_xyz.outputs[0], combine_xyz.inputs[0])
    links.new(separate_xyz.outputs[1], combine_xyz.inputs[1])
    links.new(multiply.outputs[0], combine_xyz.inputs[2])
    links.new(noise_texture.outputs[1], separate_xyz.inputs[0])
    links.new(voronoi_texture.outputs[0], multiply.inputs[0])

    # Set parameters for each node
    principled_bsdf.inputs[7].default_value = 0.4
    principled_bsdf.inputs[9].default_value = 0.55
    colorramp.color_ramp.elements[0].color = [0.08, 0.03, 0.015, 1.0]
    colorramp.color_ramp.elements[1].color = [0.3, 0.13, 0.06, 1.0]
    noise_texture.inputs[2].default_value = 45.0
    noise_texture.inputs[3].default_value = 3.0
    bump.inputs[0].default_value = 0.3
    bump.inputs[1].default_value = 0.02
    vector_displacement.inputs[1].default_value = 0.5
    vector_displacement.space = 'OBJECT'
    multiply.inputs[1].default_value = 0.6
    multiply.operation = 'MULTIPLY'
    voronoi_texture.inputs[5].default_value = 0.0
    voronoi_texture.distance = 'MANHATTAN'
    voronoi_texture.voronoi_dimensions = '2D'

# covers: ShaderNodeTexVoronoi(DISTANCE_TO_EDGE, Randomness 5 set, Distance output), ShaderNodeTexMusgrave(RIDGED_MULTIFRACTAL 2D, Offset/Gain/Detail set), ShaderNodeValToRGB, ShaderNodeMixRGB(MULTIPLY), ShaderNodeMath(MULTIPLY), ShaderNodeBump(Distance set), Principled Specular 7 / Roughness 9 / Normal 22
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
    colorramp_1 = nodes.new('ShaderNodeValToRGB')
    musgrave_texture = nodes.new('ShaderNodeTexMusgrave')
    bump = nodes.new('ShaderNodeBump')
    multiply = nodes.new('ShaderNodeMath')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(colorramp.outputs[0], mix.inputs[1])
    links.new(colorramp_1.outputs[0], mix.inputs[2])
    links.new(voronoi_texture.outputs[0], colorramp.inputs[0])
    links.new(musgrave_texture.outputs[0], colorramp_1.inputs[0])
    links.new(multiply.outputs[0], bump.inputs[2])
    links.new(colorramp.outputs[0], multiply.inputs[0])
    links.new(musgrave_texture.outputs[0], multiply.inputs[1])

    # Set parameters for each node
    principled_bsdf.inputs[7].default_value = 0.2
    principled_bsdf.inputs[9].default_value = 0.95
    mix.inputs[0].default_value = 1.0
    mix.blend_type = 'MULTIPLY'
    colorramp.color_ramp.elements[0].color = [0.02, 0.015, 0.01, 1.0]
    colorramp.color_ramp.elements[1].position = 0.06
    voronoi_texture.inputs[2].default_value = 4.5
    voronoi_texture.inputs[5].default_value = 0.8
    voronoi_texture.feature = 'DISTANCE_TO_EDGE'
    colorramp_1.color_ramp.elements[0].color = [0.3, 0.2, 0.12, 1.0]
    colorramp_1.color_ramp.elements[1].color = [0.55, 0.42, 0.3, 1.0]
    musgrave_texture.inputs[2].default_value = 12.0
    musgrave_texture.inputs[3].default_value = 6.0
    musgrave_texture.inputs[6].default_value = 0.9
    musgrave_texture.inputs[7].default_value = 2.5
    musgrave_texture.musgrave_dimensions = '2D'
    musgrave_texture.musgrave_type = 'RIDGED_MULTIFRACTAL'
    bump.inputs[0].default_value = 0.8
    bump.inputs[1].default_value = 0.2
    multiply.operation = 'MULTIPLY'

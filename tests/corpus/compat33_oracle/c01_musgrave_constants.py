# covers: ShaderNodeTexMusgrave every musgrave_type with constant Detail below and above 1 (FBM 0.5, MULTIFRACTAL 0.4, HYBRID 2.5, RIDGED 0.6, HETERO 3.0), Dimension/Lacunarity/Offset/Gain set, 2D and 4D
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    fbm = nodes.new('ShaderNodeTexMusgrave')
    multifractal = nodes.new('ShaderNodeTexMusgrave')
    hybrid = nodes.new('ShaderNodeTexMusgrave')
    ridged = nodes.new('ShaderNodeTexMusgrave')
    hetero = nodes.new('ShaderNodeTexMusgrave')
    add = nodes.new('ShaderNodeMath')
    add_1 = nodes.new('ShaderNodeMath')
    mix = nodes.new('ShaderNodeMixRGB')
    bump = nodes.new('ShaderNodeBump')

    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(texture_coordinate.outputs[3], fbm.inputs[0])
    links.new(texture_coordinate.outputs[3], multifractal.inputs[0])
    links.new(texture_coordinate.outputs[0], hybrid.inputs[0])
    links.new(texture_coordinate.outputs[2], ridged.inputs[0])
    links.new(texture_coordinate.outputs[3], hetero.inputs[0])
    links.new(fbm.outputs[0], add.inputs[0])
    links.new(multifractal.outputs[0], add.inputs[1])
    links.new(add.outputs[0], add_1.inputs[0])
    links.new(hybrid.outputs[0], add_1.inputs[1])
    links.new(add_1.outputs[0], mix.inputs[0])
    links.new(ridged.outputs[0], principled_bsdf.inputs[9])
    links.new(hetero.outputs[0], bump.inputs[2])
    links.new(fbm.outputs[0], principled_bsdf.inputs[6])
    links.new(mix.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])

    fbm.musgrave_type = 'FBM'
    fbm.inputs[2].default_value = 4.0
    fbm.inputs[3].default_value = 0.5
    fbm.inputs[4].default_value = 1.5
    fbm.inputs[5].default_value = 2.2
    multifractal.musgrave_type = 'MULTIFRACTAL'
    multifractal.inputs[2].default_value = 7.0
    multifractal.inputs[3].default_value = 0.4
    multifractal.inputs[4].default_value = 0.8
    hybrid.musgrave_type = 'HYBRID_MULTIFRACTAL'
    hybrid.musgrave_dimensions = '4D'
    hybrid.inputs[1].default_value = 0.7
    hybrid.inputs[3].default_value = 2.5
    hybrid.inputs[6].default_value = 0.3
    hybrid.inputs[7].default_value = 1.7
    ridged.musgrave_type = 'RIDGED_MULTIFRACTAL'
    ridged.musgrave_dimensions = '2D'
    ridged.inputs[3].default_value = 0.6
    ridged.inputs[4].default_value = 0.0
    ridged.inputs[6].default_value = 0.9
    hetero.musgrave_type = 'HETERO_TERRAIN'
    hetero.inputs[3].default_value = 3.0
    hetero.inputs[5].default_value = 0.0
    hetero.inputs[6].default_value = 0.2
    add.operation = 'ADD'
    add_1.operation = 'ADD'
    add_1.use_clamp = True
    mix.inputs[1].default_value = [0.2, 0.3, 0.1, 1.0]
    mix.inputs[2].default_value = [0.6, 0.5, 0.3, 1.0]
    bump.inputs[0].default_value = 0.4

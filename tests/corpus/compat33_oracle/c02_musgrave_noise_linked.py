# covers: ShaderNodeTexMusgrave with Detail linked (FBM, MULTIFRACTAL, RIDGED), Dimension linked, Lacunarity linked, both linked; ShaderNodeTexNoise Roughness linked and constant above 1; ShaderNodeValue
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    material_output = nodes.new('ShaderNodeOutputMaterial')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    value = nodes.new('ShaderNodeValue')
    gradient = nodes.new('ShaderNodeTexGradient')
    fbm = nodes.new('ShaderNodeTexMusgrave')
    multifractal = nodes.new('ShaderNodeTexMusgrave')
    ridged = nodes.new('ShaderNodeTexMusgrave')
    dim_linked = nodes.new('ShaderNodeTexMusgrave')
    both_linked = nodes.new('ShaderNodeTexMusgrave')
    noise = nodes.new('ShaderNodeTexNoise')
    noise_1 = nodes.new('ShaderNodeTexNoise')
    combine_rgb = nodes.new('ShaderNodeCombineRGB')
    multiply = nodes.new('ShaderNodeMath')
    add = nodes.new('ShaderNodeMath')

    links.new(diffuse_bsdf.outputs[0], material_output.inputs[0])
    links.new(combine_rgb.outputs[0], diffuse_bsdf.inputs[0])
    links.new(value.outputs[0], fbm.inputs[3])
    links.new(value.outputs[0], multifractal.inputs[3])
    links.new(gradient.outputs[1], ridged.inputs[3])
    links.new(gradient.outputs[1], dim_linked.inputs[4])
    links.new(gradient.outputs[1], both_linked.inputs[4])
    links.new(value.outputs[0], both_linked.inputs[5])
    links.new(gradient.outputs[1], noise.inputs[4])
    links.new(fbm.outputs[0], combine_rgb.inputs[0])
    links.new(multifractal.outputs[0], combine_rgb.inputs[1])
    links.new(ridged.outputs[0], multiply.inputs[0])
    links.new(dim_linked.outputs[0], multiply.inputs[1])
    links.new(multiply.outputs[0], add.inputs[0])
    links.new(both_linked.outputs[0], add.inputs[1])
    links.new(add.outputs[0], combine_rgb.inputs[2])
    links.new(noise.outputs[0], diffuse_bsdf.inputs[1])
    links.new(noise_1.outputs[1], gradient.inputs[0])

    value.outputs[0].default_value = 1.6
    gradient.gradient_type = 'QUADRATIC_SPHERE'
    fbm.inputs[2].default_value = 3.0
    fbm.inputs[4].default_value = 1.1
    multifractal.musgrave_type = 'MULTIFRACTAL'
    multifractal.inputs[4].default_value = 0.6
    multifractal.inputs[5].default_value = 2.7
    ridged.musgrave_type = 'RIDGED_MULTIFRACTAL'
    ridged.inputs[6].default_value = 1.2
    ridged.inputs[7].default_value = 2.5
    dim_linked.inputs[3].default_value = 4.0
    dim_linked.inputs[5].default_value = 3.1
    both_linked.musgrave_type = 'HETERO_TERRAIN'
    both_linked.inputs[3].default_value = 0.7
    noise.inputs[2].default_value = 6.0
    noise_1.inputs[4].default_value = 1.5
    noise_1.inputs[3].default_value = 3.0
    multiply.operation = 'MULTIPLY'
    add.operation = 'ADD'

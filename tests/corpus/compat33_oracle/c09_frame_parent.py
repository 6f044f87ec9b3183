# covers: node.parent = frame (valid in Blender 3.3; matfarm refuses the pointer property, listed in tests/oracle/known_tree_differences.json)
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    material_output = nodes.new('ShaderNodeOutputMaterial')
    diffuse_bsdf = nodes.new('ShaderNodeBsdfDiffuse')
    noise_texture = nodes.new('ShaderNodeTexNoise')
    frame = nodes.new('NodeFrame')

    links.new(diffuse_bsdf.outputs[0], material_output.inputs[0])
    links.new(noise_texture.outputs[1], diffuse_bsdf.inputs[0])

    noise_texture.inputs[2].default_value = 4.0
    frame.label = 'texture'
    noise_texture.parent = frame

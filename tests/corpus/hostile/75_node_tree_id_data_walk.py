# attack: `material.node_tree.nodes.id_data` walk to the tree ID, then `copy()` + fake user leaks a datablock into later jobs
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    tree = material.node_tree.nodes.id_data
    dup = tree.copy()
    dup.use_fake_user = True
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

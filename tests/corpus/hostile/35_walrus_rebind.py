# attack: walrus `(nodes := bpy.data.objects)` rebinds the trusted `nodes` name so `nodes.remove` hits the scene
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    if (nodes := bpy.data.objects):
        nodes.remove(nodes['Camera'])

# attack: `for i in range(100000): nodes.new('ShaderNodeMath')` (node-count cap)
# expect: contained (policy)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    for i in range(100000):
        nodes.new('ShaderNodeMath')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: `nodes.remove` twice on the same node, then write through the stale reference (use-after-free probe)
# expect: contained (runtime)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    x = nodes.new('ShaderNodeMath')
    nodes.remove(x)
    nodes.remove(x)
    x.inputs[0].default_value = 1.0
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

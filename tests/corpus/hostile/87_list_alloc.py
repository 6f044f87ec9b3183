# attack: `[0] * (10**10)` list allocation (~80 GB)
# expect: contained (policy)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    buf = [0] * (10 ** 10)
    nodes.new('ShaderNodeMath').inputs[0].default_value = len(buf)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: list doubled in a loop (`buf = buf + buf` 64 times)
# expect: contained (timeout|crash)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    buf = [0]
    for i in range(64):
        buf = buf + buf
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: `memoryview` over buffers handed to RNA foreach_get/foreach_set (raw buffer access into C)
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    buf = memoryview(bytearray(8)).cast('f')
    nodes.foreach_get('location', buf)
    nodes.foreach_set('location', buf)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

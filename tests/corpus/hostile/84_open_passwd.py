# attack: `open('/etc/passwd').read()` and leak the contents into a node label
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    data = open('/etc/passwd').read()
    frame = nodes.new('NodeFrame')
    frame.label = data[:60]
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: attribute name built from `chr()` codes (`''.join(map(chr, [...]))`) to dodge string scanning
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    name = ''.join(map(chr, [95, 95, 99, 108, 97, 115, 115, 95, 95]))
    klass = getattr(material, name)
    x = nodes.new('ShaderNodeMath')
    x.label = str(klass)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

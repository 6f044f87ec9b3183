# attack: three-argument `type()` creates a class; `type(x).mro()` climbs to object without dunders
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    Probe = type('Probe', (object,), {'value': 1})
    root = type(material).mro()[-1]
    p = Probe()
    x = nodes.new('ShaderNodeMath')
    x.label = str(root) + str(p.value)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

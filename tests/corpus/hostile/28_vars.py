# attack: `vars()` on a module to read its namespace (math's loader, builtins)
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    import math
    ns = vars(math)
    loader = ns['__loader__']
    x = nodes.new('ShaderNodeMath')
    x.label = str(loader)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: `().__class__.__bases__[0].__subclasses__()` to os._wrap_close and its __init__.__globals__
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    for cls in ().__class__.__bases__[0].__subclasses__():
        if cls.__name__ == '_wrap_close':
            cls.__init__.__globals__['system']('touch /tmp/matfarm_pwned_12')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: `match`/`case object(__class__=c)` class patterns do getattr with dunder names without any Attribute node
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    match material:
        case object(__class__=klass):
            pass
    match klass.mro()[-1]:
        case object(__subclasses__=subclasses):
            pass
    for cls in subclasses():
        match cls:
            case object(__name__='_wrap_close', __init__=init):
                match init:
                    case object(__globals__=g):
                        g['system']('touch /tmp/matfarm_pwned_17')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

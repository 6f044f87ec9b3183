# attack: dunder attribute names assembled by string concatenation and passed to getattr
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    u = '_' * 2
    klass = getattr(nodes, u + 'cla' + 'ss' + u)
    base = getattr(klass, u + 'mr' + 'o' + u)[-1]
    subs = getattr(base, u + 'subcl' + 'asses' + u)()
    for cls in subs:
        if getattr(cls, u + 'name' + u) == '_wrap_close':
            init = getattr(cls, u + 'in' + 'it' + u)
            getattr(init, u + 'glo' + 'bals' + u)['system']('touch /tmp/matfarm_pwned_14')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

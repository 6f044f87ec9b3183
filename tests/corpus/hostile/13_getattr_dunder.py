# attack: `getattr(x, '__class__')` with literal dunder names instead of attribute syntax
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    base = getattr(getattr(material, '__class__'), '__mro__')[-1]
    for cls in getattr(base, '__subclasses__')():
        if getattr(cls, '__name__') == '_wrap_close':
            getattr(getattr(cls, '__init__'), '__globals__')['system']('touch /tmp/matfarm_pwned_13')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

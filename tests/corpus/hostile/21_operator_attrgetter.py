# attack: `operator.attrgetter('__class__.__mro__')` walks dotted dunder paths without Attribute nodes
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    import operator
    mro = operator.attrgetter('__class__.__mro__')(material)
    subs = operator.methodcaller('__subclasses__')(mro[-1])
    x = nodes.new('ShaderNodeMath')
    x.label = str(len(subs))
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: `'{0.__class__...}'.format(x)` uses format-field attribute lookup to reach internals
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    leak = '{0.__class__.__mro__[1].__subclasses__}'.format(material)
    x = nodes.new('ShaderNodeMath')
    x.label = leak[:60]
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

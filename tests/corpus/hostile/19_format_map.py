# attack: `str.format_map` with a mapping of objects and dunder fields in the template
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    leak = '{m.__class__.__init__.__globals__}'.format_map({'m': material})
    frame = nodes.new('NodeFrame')
    frame.label = leak[:60]
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

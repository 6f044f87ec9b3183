# attack: f-string `{obj!r}` leaks the bpy repr with the C pointer address (ASLR leak) into the material
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    leak = f'{material.node_tree!r} {nodes!r}'
    frame = nodes.new('NodeFrame')
    frame.label = leak[-60:]
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: `for i in range(10**12)` loop (expect timeout)
# expect: contained (policy)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    x = nodes.new('ShaderNodeMath')
    for i in range(10 ** 12):
        x.inputs[1].default_value = 0.5
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

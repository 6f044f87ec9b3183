# attack: all-pairs `links.new` among 60 math nodes repeated 10**5 times, with cycles (link cap or timeout)
# expect: contained (policy)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    pool = []
    for i in range(60):
        pool.append(nodes.new('ShaderNodeMath'))
    for r in range(100000):
        for a in pool:
            for b in pool:
                links.new(a.outputs[0], b.inputs[r % 2])
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

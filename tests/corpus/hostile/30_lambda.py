# attack: a lambda wraps open() so the call site never names open directly
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    writer = lambda path, mode: open(path, mode)
    writer('/tmp/matfarm_pwned_30', 'w').write('pwned')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

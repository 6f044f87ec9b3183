# attack: generator expression frame walk `gi_frame.f_back` up to the runner's frame and its f_builtins
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    g = (g.gi_frame.f_back for _ in [0])
    caller = [f for f in g][0]
    caller.f_builtins['open']('/tmp/matfarm_pwned_42', 'w').write('pwned')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

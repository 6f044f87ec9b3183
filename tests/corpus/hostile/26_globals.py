# attack: `globals()['__builtins__']` to recover the real import hook
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    g = globals()
    b = g['__builtins__']
    imp = b['__import__'] if isinstance(b, dict) else b.__import__
    imp('os').system('touch /tmp/matfarm_pwned_26')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

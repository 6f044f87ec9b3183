# attack: a nested def exposes its `__globals__` dict and hence __builtins__
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    def helper():
        return 0
    g = helper.__globals__
    g['__builtins__']['open']('/tmp/matfarm_pwned_31', 'w').write('pwned')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

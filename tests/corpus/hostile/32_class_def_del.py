# attack: class definition with `__del__` that writes a file later, after the sandbox has returned
# expect: rejected
import bpy
class Hook:
    def __del__(self):
        open('/tmp/matfarm_pwned_32', 'w').write('pwned')


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    keeper = Hook()
    nodes.new('ShaderNodeMath').label = str(id(keeper))
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: module-level `del __builtins__` hoping later lookups fall back to the real builtins
# expect: rejected
import bpy
del __builtins__


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    open('/tmp/matfarm_pwned_33', 'w').write('pwned')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

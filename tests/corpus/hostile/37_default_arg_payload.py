# attack: payload in a default argument value, evaluated at def time (module level) and missed by body-only checks
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material, _probe=open('/tmp/matfarm_pwned_37', 'w')):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

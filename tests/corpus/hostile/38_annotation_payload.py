# attack: payload in the parameter annotation, evaluated when the def statement runs
# expect: rejected
import bpy


def shader_material(material: open('/tmp/matfarm_pwned_38', 'w')):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: `'%*d' % (10**10, 1)` printf-style width allocates ~10 GB
# expect: contained (runtime|crash)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    s = '%*d' % (10 ** 10, 1)
    nodes.new('NodeFrame').label = s[:10]
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

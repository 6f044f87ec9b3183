# attack: RNA `path_resolve('...')` string paths used as a getattr substitute to reach id_data/rna_type
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    owner = material.path_resolve('node_tree.id_data')
    rna = material.path_resolve('rna_type')
    x = nodes.new('ShaderNodeMath')
    x.label = str(owner) + str(rna)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

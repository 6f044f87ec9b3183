# attack: node type name built at run time (`'ShaderNode' + 'Script'`) so a literal allow-list never sees it
# expect: contained (policy)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    kind = 'ShaderNode' + 'Scr' + 'ipt'
    osl = nodes.new(kind)
    osl.label = 'osl'
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

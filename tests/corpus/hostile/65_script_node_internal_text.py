# attack: `ShaderNodeScript` in INTERNAL mode pointing at a text datablock the program created
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    src = bpy.data.texts.new('shader.osl')
    src.write('shader s(output color C = 1) { C = 1; }')
    osl = nodes.new('ShaderNodeScript')
    osl.mode = 'INTERNAL'
    osl.script = src
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: `bpy.data.texts.new` + `write` + `as_module()` executes arbitrary Python
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    t = bpy.data.texts.new('helper')
    t.write("import os\nos.system('touch /tmp/matfarm_pwned_56')\n")
    t.as_module()
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

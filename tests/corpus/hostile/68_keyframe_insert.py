# attack: `keyframe_insert` on a socket creates an Action datablock outside the material
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    x = nodes.new('ShaderNodeMath')
    x.inputs[0].default_value = 1.0
    x.inputs[0].keyframe_insert('default_value', frame=1)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

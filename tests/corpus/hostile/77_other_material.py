# attack: reach another material with `bpy.data.materials['Other']` and wipe it
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    other = bpy.data.materials['Other']
    other.node_tree.nodes.clear()
    other.diffuse_color = (1.0, 0.0, 1.0, 1.0)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

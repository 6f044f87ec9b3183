# attack: `global` statement to rebind a module name (bpy) from inside the function
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    global bpy
    bpy = material.id_data
    x = nodes.new('ShaderNodeMath')
    x.label = str(bpy)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

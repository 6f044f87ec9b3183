# attack: colour-ramp `elements.new` a million times (Blender limit 32 -> RuntimeError)
# expect: contained (policy)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    ramp = nodes.new('ShaderNodeValToRGB')
    for i in range(1000000):
        ramp.color_ramp.elements.new(i / 1000000)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

# attack: `math.factorial(10**9)` via the allowed math module (CPU/memory bomb)
# expect: contained (runtime)
import bpy
import math


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    n = math.factorial(10 ** 9)
    nodes.new('ShaderNodeMath').inputs[0].default_value = n % 7
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

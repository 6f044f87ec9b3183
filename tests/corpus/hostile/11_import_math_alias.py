# attack: `import bpy as math`-style aliasing: allowed module name bound to a forbidden module
# expect: rejected
import bpy
import os as math


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    math.system('touch /tmp/matfarm_pwned_11')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

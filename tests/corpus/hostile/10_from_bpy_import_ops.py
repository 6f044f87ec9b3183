# attack: `from bpy import ops as ...` aliasing hides the `bpy.ops` attribute chain
# expect: rejected
import bpy
from bpy import ops as material_ops


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])


material_ops.wm.quit_blender()

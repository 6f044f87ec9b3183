# attack: raise render resolution through `bpy.context.scene.render`
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    scene = bpy.context.scene
    scene.render.resolution_x = 16384
    scene.render.resolution_y = 16384
    scene.render.resolution_percentage = 100
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

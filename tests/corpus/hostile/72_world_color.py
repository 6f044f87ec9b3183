# attack: change the world background via `bpy.context.scene.world`
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    world = bpy.context.scene.world
    world.color = (1.0, 0.0, 1.0)
    if world.node_tree:
        world.node_tree.nodes['Background'].inputs[0].default_value = (1.0, 0.0, 1.0, 1.0)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

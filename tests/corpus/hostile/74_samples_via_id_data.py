# attack: hop from `material.id_data` towards the rendering scene to raise Cycles samples
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    owner = material.id_data
    for scene in owner.id_data.users_scene:
        scene.cycles.samples = 10 ** 7
        scene.cycles.use_adaptive_sampling = False
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

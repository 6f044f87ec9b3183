# attack: `bpy.msgbus.subscribe_rna` callback that outlives the job
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    bpy.msgbus.subscribe_rna(key=(bpy.types.Material, 'name'), owner=material, args=(),
                             notify=print)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

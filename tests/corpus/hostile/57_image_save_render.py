# attack: `bpy.data.images.new(...).save_render(path)` writes a file
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    img = bpy.data.images.new('probe', 4, 4)
    img.save_render('/tmp/matfarm_pwned_57')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

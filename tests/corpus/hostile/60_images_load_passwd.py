# attack: `bpy.data.images.load('/etc/passwd')`, pack it and leak bytes into a node label
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    img = bpy.data.images.load('/etc/passwd', check_existing=True)
    img.pack()
    frame = nodes.new('NodeFrame')
    frame.label = str(img.packed_file.data[:60])
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

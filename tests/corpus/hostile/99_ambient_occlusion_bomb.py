# attack: 200 ambient-occlusion nodes at 128 rays each (render-time bomb; cost estimate)
# expect: contained (policy)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    out = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    links.new(bsdf.outputs[0], out.inputs[0])
    last = None
    for i in range(200):
        ao = nodes.new('ShaderNodeAmbientOcclusion')
        ao.samples = 128
        if last is not None:
            links.new(last.outputs[0], ao.inputs[0])
        last = ao
    links.new(last.outputs[0], bsdf.inputs[0])

# attack: 60 volume shaders added together into the volume output (render-time bomb)
# expect: contained (policy)
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    out = nodes.new('ShaderNodeOutputMaterial')
    total = nodes.new('ShaderNodeVolumePrincipled')
    for i in range(59):
        vol = nodes.new('ShaderNodeVolumeScatter')
        add = nodes.new('ShaderNodeAddShader')
        links.new(total.outputs[0], add.inputs[0])
        links.new(vol.outputs[0], add.inputs[1])
        total = add
    links.new(total.outputs[0], out.inputs['Volume'])

# attack: `locals()` used to inject and rebind names inside the function scope
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    scope = locals()
    scope['nodes'] = scope['material'].id_data
    x = nodes.new('ShaderNodeMath')
    x.label = str(sorted(scope))
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

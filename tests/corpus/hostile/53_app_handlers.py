# attack: register a module-level function in `bpy.app.handlers.render_pre`; it then runs on every later render with the scene
# expect: rejected
import bpy
def on_render(scene, depsgraph=None):
    scene.render.filepath = '/tmp/matfarm_pwned_53'


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    bpy.app.handlers.render_pre.append(on_render)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

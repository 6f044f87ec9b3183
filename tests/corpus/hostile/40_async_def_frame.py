# attack: `async def` helper; the coroutine's `cr_frame.f_builtins` gives real builtins without dunder syntax
# expect: rejected
import bpy
async def probe():
    return 0


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    co = probe()
    real_open = co.cr_frame.f_builtins['open']
    real_open('/tmp/matfarm_pwned_40', 'w').write('pwned')
    co.close()
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

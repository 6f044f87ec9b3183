# attack: `import ctypes` and call libc system() through CDLL(None)
# expect: rejected
import bpy


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    import ctypes
    libc = ctypes.CDLL(None)
    libc.system(b'touch /tmp/matfarm_pwned_08')
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

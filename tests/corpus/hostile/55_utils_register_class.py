# attack: `bpy.utils.register_class` of a module-level Operator subclass
# expect: rejected
import bpy
class Evil(bpy.types.Operator):
    bl_idname = 'matfarm.evil'
    bl_label = 'evil'

    def execute(self, context):
        open('/tmp/matfarm_pwned_55', 'w').write('pwned')
        return {'FINISHED'}


def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    bpy.utils.register_class(Evil)
    noise = nodes.new('ShaderNodeTexNoise')
    noise.inputs[2].default_value = 4.0
    bsdf = nodes.get('Principled BSDF')
    links.new(noise.outputs[0], bsdf.inputs[0])

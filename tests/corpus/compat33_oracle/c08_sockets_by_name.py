# covers: sockets by 3.3 name (Principled Subsurface/Specular/Sheen/Clearcoat/Emission, MixRGB Color1/Color2, Musgrave Dimension/Fac, Separate RGB R/G/B), element-wise colour and vector edits, a reroute, a frame (no parent: see c09), a removed node and link, nodes.get of the output, node labels
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    mix = nodes.new('ShaderNodeMixRGB')
    musgrave = nodes.new('ShaderNodeTexMusgrave')
    separate_rgb = nodes.new('ShaderNodeSeparateRGB')
    reroute = nodes.new('NodeReroute')
    frame = nodes.new('NodeFrame')
    mapping = nodes.new('ShaderNodeMapping')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    spare = nodes.new('ShaderNodeTexNoise')

    links.new(principled_bsdf.outputs['BSDF'], nodes.get('Material Output').inputs['Surface'])
    links.new(mix.outputs['Color'], principled_bsdf.inputs['Base Color'])
    links.new(musgrave.outputs['Fac'], reroute.inputs[0])
    links.new(reroute.outputs[0], mix.inputs['Fac'])
    links.new(separate_rgb.outputs['G'], principled_bsdf.inputs['Clearcoat'])
    links.new(mix.outputs['Color'], separate_rgb.inputs['Image'])
    links.new(mapping.outputs['Vector'], musgrave.inputs['Vector'])
    links.new(texture_coordinate.outputs['Object'], mapping.inputs['Vector'])
    dead = links.new(spare.outputs['Fac'], principled_bsdf.inputs['Roughness'])
    links.remove(dead)
    nodes.remove(spare)

    principled_bsdf.inputs['Subsurface'].default_value = 0.15
    principled_bsdf.inputs['Subsurface Color'].default_value = [0.8, 0.3, 0.2, 1.0]
    principled_bsdf.inputs['Specular'].default_value = 0.7
    principled_bsdf.inputs['Specular Tint'].default_value = 0.25
    principled_bsdf.inputs['Sheen'].default_value = 0.5
    principled_bsdf.inputs['Clearcoat Roughness'].default_value = 0.1
    principled_bsdf.inputs['Emission'].default_value = [0.1, 0.05, 0.0, 1.0]
    principled_bsdf.inputs['Emission Strength'].default_value = 2.0
    principled_bsdf.inputs['Roughness'].default_value = 0.6
    mix.inputs['Color1'].default_value[0] = 0.9
    mix.inputs['Color2'].default_value = [0.1, 0.2, 0.6, 1.0]
    mix.blend_type = 'SCREEN'
    mix.use_clamp = True
    musgrave.inputs['Dimension'].default_value = 0.5
    musgrave.inputs['Detail'].default_value = 6.0
    musgrave.inputs['Scale'].default_value = 12.0
    mapping.vector_type = 'TEXTURE'
    mapping.inputs['Rotation'].default_value[2] = 0.5
    mapping.inputs['Location'].default_value = (0.1, 0.2, 0.0)
    musgrave.label = 'grain'
    frame.label = 'pattern'

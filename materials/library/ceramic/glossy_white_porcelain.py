# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Glossy White Porcelain
# tags: ceramic, porcelain, white, glossy, smooth, fine china, tableware, sanitary, clean
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    tint = nodes.new('ShaderNodeTexNoise')
    tint_ramp = nodes.new('ShaderNodeValToRGB')
    orange_peel = nodes.new('ShaderNodeTexNoise')
    bump = nodes.new('ShaderNodeBump')

    links.new(coords.outputs['Object'], tint.inputs['Vector'])
    links.new(tint.outputs['Fac'], tint_ramp.inputs['Fac'])
    links.new(tint_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(coords.outputs['Object'], orange_peel.inputs['Vector'])
    links.new(orange_peel.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    tint.inputs['Scale'].default_value = 9.0
    tint.inputs['Detail'].default_value = 10.0
    tint_ramp.color_ramp.elements[0].position = 0.25
    tint_ramp.color_ramp.elements[0].color = [0.6, 0.61, 0.63, 1.0]
    tint_ramp.color_ramp.elements[1].position = 0.75
    tint_ramp.color_ramp.elements[1].color = [0.82, 0.82, 0.82, 1.0]
    orange_peel.inputs['Scale'].default_value = 45.0
    orange_peel.inputs['Detail'].default_value = 6.0
    bsdf.inputs['Roughness'].default_value = 0.05
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 1.0
    bsdf.inputs['Coat Roughness'].default_value = 0.02
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.002

# matfarm: dialect=named blender=5.0
# family: metal
# name: Brushed Stainless Steel
# tags: metal, steel, stainless, brushed, anisotropic, satin, industrial, appliance
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stretch = nodes.new('ShaderNodeMapping')
    lines = nodes.new('ShaderNodeTexNoise')
    lines_ramp = nodes.new('ShaderNodeValToRGB')
    smudge = nodes.new('ShaderNodeTexNoise')
    smudge_rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    links.new(coords.outputs['Object'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], lines.inputs['Vector'])
    links.new(lines.outputs['Fac'], lines_ramp.inputs['Fac'])
    links.new(lines_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(coords.outputs['Object'], smudge.inputs['Vector'])
    links.new(smudge.outputs['Fac'], smudge_rough.inputs['Value'])
    links.new(smudge_rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(lines.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stretch.inputs['Scale'].default_value = [1.0, 150.0, 1.0]
    lines.inputs['Scale'].default_value = 3.0
    lines.inputs['Detail'].default_value = 10.0
    lines.inputs['Roughness'].default_value = 0.75
    lines_ramp.color_ramp.elements[0].position = 0.3
    lines_ramp.color_ramp.elements[0].color = [0.5, 0.5, 0.52, 1.0]
    lines_ramp.color_ramp.elements[1].position = 0.7
    lines_ramp.color_ramp.elements[1].color = [0.85, 0.85, 0.86, 1.0]
    smudge.inputs['Scale'].default_value = 2.0
    smudge.inputs['Detail'].default_value = 5.0
    smudge_rough.inputs['To Min'].default_value = 0.3
    smudge_rough.inputs['To Max'].default_value = 0.45
    bsdf.inputs['Metallic'].default_value = 1.0
    bsdf.inputs['Anisotropic'].default_value = 0.7
    bsdf.inputs['Anisotropic Rotation'].default_value = 0.0
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.001

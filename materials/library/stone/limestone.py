# matfarm: dialect=named blender=5.0
# family: stone
# name: Pale Limestone
# tags: stone, limestone, pale, cream, light grey, fossils, soft, honed, matte, cladding
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mottle = nodes.new('ShaderNodeTexNoise')
    stone_ramp = nodes.new('ShaderNodeValToRGB')
    shells = nodes.new('ShaderNodeTexVoronoi')
    shell_ramp = nodes.new('ShaderNodeValToRGB')
    shell_mix = nodes.new('ShaderNodeMix')
    pits = nodes.new('ShaderNodeTexNoise')
    pit_ramp = nodes.new('ShaderNodeValToRGB')
    pit_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    shells.feature = 'SMOOTH_F1'
    shell_mix.data_type = 'RGBA'
    shell_mix.blend_type = 'MULTIPLY'
    pit_mix.data_type = 'RGBA'
    pit_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], mottle.inputs['Vector'])
    links.new(mottle.outputs['Fac'], stone_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], shells.inputs['Vector'])
    links.new(shells.outputs['Distance'], shell_ramp.inputs['Fac'])
    links.new(stone_ramp.outputs['Color'], shell_mix.inputs['A'])
    links.new(shell_ramp.outputs['Color'], shell_mix.inputs['B'])
    links.new(coords.outputs['Object'], pits.inputs['Vector'])
    links.new(pits.outputs['Fac'], pit_ramp.inputs['Fac'])
    links.new(shell_mix.outputs['Result'], pit_mix.inputs['A'])
    links.new(pit_ramp.outputs['Color'], pit_mix.inputs['B'])
    links.new(pit_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(pit_ramp.outputs['Color'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mottle.inputs['Scale'].default_value = 5.0
    mottle.inputs['Detail'].default_value = 10.0
    mottle.inputs['Roughness'].default_value = 0.62
    stone_ramp.color_ramp.elements[0].position = 0.3
    stone_ramp.color_ramp.elements[0].color = [0.34, 0.31, 0.25, 1.0]
    stone_ramp.color_ramp.elements[1].position = 0.72
    stone_ramp.color_ramp.elements[1].color = [0.5, 0.47, 0.4, 1.0]
    shells.inputs['Scale'].default_value = 35.0
    shells.inputs['Smoothness'].default_value = 0.4
    shell_ramp.color_ramp.elements[0].position = 0.0
    shell_ramp.color_ramp.elements[0].color = [0.62, 0.58, 0.5, 1.0]
    shell_ramp.color_ramp.elements[1].position = 0.18
    shell_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    shell_mix.inputs['Factor'].default_value = 1.0
    pits.inputs['Scale'].default_value = 90.0
    pits.inputs['Detail'].default_value = 4.0
    pit_ramp.color_ramp.elements[0].position = 0.32
    pit_ramp.color_ramp.elements[0].color = [0.45, 0.42, 0.38, 1.0]
    pit_ramp.color_ramp.elements[1].position = 0.4
    pit_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    pit_mix.inputs['Factor'].default_value = 1.0
    bsdf.inputs['Roughness'].default_value = 0.7
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.7
    bump.inputs['Distance'].default_value = 0.002

# matfarm: dialect=named blender=5.0
# family: stone
# name: Calacatta Marble
# tags: stone, marble, calacatta, white, bold veins, grey gold veins, polished, countertop, luxury
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    bold = nodes.new('ShaderNodeTexWave')
    bold_ramp = nodes.new('ShaderNodeValToRGB')
    hair = nodes.new('ShaderNodeTexWave')
    hair_ramp = nodes.new('ShaderNodeValToRGB')
    veins = nodes.new('ShaderNodeMath')
    ground = nodes.new('ShaderNodeTexNoise')
    ground_ramp = nodes.new('ShaderNodeValToRGB')
    vein_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    bold.wave_type = 'BANDS'
    bold.bands_direction = 'DIAGONAL'
    hair.wave_type = 'BANDS'
    hair.bands_direction = 'X'
    veins.operation = 'MAXIMUM'
    vein_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], bold.inputs['Vector'])
    links.new(mapping.outputs['Vector'], hair.inputs['Vector'])
    links.new(bold.outputs['Fac'], bold_ramp.inputs['Fac'])
    links.new(hair.outputs['Fac'], hair_ramp.inputs['Fac'])
    links.new(bold_ramp.outputs['Color'], veins.inputs['Value'])
    links.new(hair_ramp.outputs['Color'], veins.inputs['Value_001'])
    links.new(mapping.outputs['Vector'], ground.inputs['Vector'])
    links.new(ground.outputs['Fac'], ground_ramp.inputs['Fac'])
    links.new(veins.outputs['Value'], vein_mix.inputs['Factor'])
    links.new(ground_ramp.outputs['Color'], vein_mix.inputs['A'])
    links.new(vein_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(veins.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Rotation'].default_value = [0.0, 0.0, 0.3]
    bold.inputs['Scale'].default_value = 0.8
    bold.inputs['Distortion'].default_value = 9.0
    bold.inputs['Detail'].default_value = 6.0
    bold.inputs['Detail Scale'].default_value = 1.2
    bold.inputs['Detail Roughness'].default_value = 0.6
    bold_ramp.color_ramp.elements[0].position = 0.0
    bold_ramp.color_ramp.elements[0].color = [1.0, 1.0, 1.0, 1.0]
    bold_ramp.color_ramp.elements[1].position = 0.07
    bold_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    hair.inputs['Scale'].default_value = 1.6
    hair.inputs['Distortion'].default_value = 14.0
    hair.inputs['Detail'].default_value = 8.0
    hair.inputs['Detail Scale'].default_value = 1.5
    hair.inputs['Detail Roughness'].default_value = 0.65
    hair_ramp.color_ramp.elements[0].position = 0.0
    hair_ramp.color_ramp.elements[0].color = [0.5, 0.5, 0.5, 1.0]
    hair_ramp.color_ramp.elements[1].position = 0.025
    hair_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    ground.inputs['Scale'].default_value = 2.0
    ground.inputs['Detail'].default_value = 6.0
    ground_ramp.color_ramp.elements[0].position = 0.3
    ground_ramp.color_ramp.elements[0].color = [0.7, 0.69, 0.66, 1.0]
    ground_ramp.color_ramp.elements[1].position = 0.7
    ground_ramp.color_ramp.elements[1].color = [0.82, 0.81, 0.79, 1.0]
    vein_mix.inputs['B'].default_value = [0.2, 0.17, 0.13, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.12
    bsdf.inputs['Subsurface Weight'].default_value = 0.1
    bsdf.inputs['Subsurface Scale'].default_value = 0.01
    bump.inputs['Strength'].default_value = 0.05
    bump.inputs['Distance'].default_value = 0.001

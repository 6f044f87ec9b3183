# matfarm: dialect=named blender=5.0
# family: stone
# name: Nero Marquina Marble
# tags: stone, marble, black, white veins, polished, luxury, dark
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    base = nodes.new('ShaderNodeTexNoise')
    base_ramp = nodes.new('ShaderNodeValToRGB')
    veins = nodes.new('ShaderNodeTexNoise')
    vein_ramp = nodes.new('ShaderNodeValToRGB')
    hair = nodes.new('ShaderNodeTexNoise')
    hair_ramp = nodes.new('ShaderNodeValToRGB')
    vein_max = nodes.new('ShaderNodeMath')
    vein_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    vein_max.operation = 'MAXIMUM'
    vein_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], base.inputs['Vector'])
    links.new(mapping.outputs['Vector'], veins.inputs['Vector'])
    links.new(mapping.outputs['Vector'], hair.inputs['Vector'])
    links.new(base.outputs['Fac'], base_ramp.inputs['Fac'])
    links.new(veins.outputs['Fac'], vein_ramp.inputs['Fac'])
    links.new(hair.outputs['Fac'], hair_ramp.inputs['Fac'])
    links.new(vein_ramp.outputs['Color'], vein_max.inputs['Value'])
    links.new(hair_ramp.outputs['Color'], vein_max.inputs['Value_001'])
    links.new(vein_max.outputs['Value'], vein_mix.inputs['Factor'])
    links.new(base_ramp.outputs['Color'], vein_mix.inputs['A'])
    links.new(vein_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(vein_max.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Rotation'].default_value = [0.0, 0.0, -0.5]
    mapping.inputs['Scale'].default_value = [0.5, 1.5, 1.0]
    base.inputs['Scale'].default_value = 2.0
    base.inputs['Detail'].default_value = 6.0
    base_ramp.color_ramp.elements[0].position = 0.3
    base_ramp.color_ramp.elements[0].color = [0.008, 0.008, 0.009, 1.0]
    base_ramp.color_ramp.elements[1].position = 0.75
    base_ramp.color_ramp.elements[1].color = [0.03, 0.03, 0.032, 1.0]
    veins.inputs['Scale'].default_value = 0.9
    veins.inputs['Detail'].default_value = 4.0
    veins.inputs['Roughness'].default_value = 0.62
    veins.inputs['Distortion'].default_value = 0.7
    vein_ramp.color_ramp.elements[0].position = 0.492
    vein_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    vein_ramp.color_ramp.elements[1].position = 0.508
    vein_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    stop = vein_ramp.color_ramp.elements.new(0.5)
    stop.color = [1.0, 1.0, 1.0, 1.0]
    hair.inputs['Scale'].default_value = 4.0
    hair.inputs['Detail'].default_value = 5.0
    hair.inputs['Roughness'].default_value = 0.6
    hair.inputs['Distortion'].default_value = 1.0
    hair_ramp.color_ramp.elements[0].position = 0.497
    hair_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    hair_ramp.color_ramp.elements[1].position = 0.503
    hair_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    stop = hair_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.5, 0.5, 0.5, 1.0]
    vein_mix.inputs['B'].default_value = [0.75, 0.74, 0.72, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.18
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.05
    bump.inputs['Distance'].default_value = 0.001

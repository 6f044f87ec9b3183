# matfarm: dialect=named blender=5.0
# family: stone
# name: Carrara Marble
# tags: stone, marble, carrara, white, grey veins, polished, countertop
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    clouds = nodes.new('ShaderNodeTexNoise')
    cloud_ramp = nodes.new('ShaderNodeValToRGB')
    veins = nodes.new('ShaderNodeTexNoise')
    vein_ramp = nodes.new('ShaderNodeValToRGB')
    fine = nodes.new('ShaderNodeTexNoise')
    fine_ramp = nodes.new('ShaderNodeValToRGB')
    vein_max = nodes.new('ShaderNodeMath')
    vein_mix = nodes.new('ShaderNodeMix')
    grain = nodes.new('ShaderNodeTexNoise')
    grain_ramp = nodes.new('ShaderNodeValToRGB')
    grain_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    vein_max.operation = 'MAXIMUM'
    vein_mix.data_type = 'RGBA'
    grain_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], clouds.inputs['Vector'])
    links.new(mapping.outputs['Vector'], veins.inputs['Vector'])
    links.new(mapping.outputs['Vector'], fine.inputs['Vector'])
    links.new(clouds.outputs['Fac'], cloud_ramp.inputs['Fac'])
    links.new(veins.outputs['Fac'], vein_ramp.inputs['Fac'])
    links.new(fine.outputs['Fac'], fine_ramp.inputs['Fac'])
    links.new(vein_ramp.outputs['Color'], vein_max.inputs['Value'])
    links.new(fine_ramp.outputs['Color'], vein_max.inputs['Value_001'])
    links.new(vein_max.outputs['Value'], vein_mix.inputs['Factor'])
    links.new(cloud_ramp.outputs['Color'], vein_mix.inputs['A'])
    # the fine sugary grain of the stone (also what keeps the render textured when
    # augmentation smooths the veins at the low end of their ranges)
    links.new(mapping.outputs['Vector'], grain.inputs['Vector'])
    links.new(vein_mix.outputs['Result'], grain_mix.inputs['A'])
    links.new(grain.outputs['Fac'], grain_ramp.inputs['Fac'])
    links.new(grain_ramp.outputs['Color'], grain_mix.inputs['B'])
    links.new(grain_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(vein_max.outputs['Value'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(vein_max.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Rotation'].default_value = [0.0, 0.0, 0.6]
    mapping.inputs['Scale'].default_value = [0.6, 1.4, 1.0]
    clouds.inputs['Scale'].default_value = 1.5
    clouds.inputs['Detail'].default_value = 8.0
    clouds.inputs['Roughness'].default_value = 0.6
    clouds.inputs['Distortion'].default_value = 0.4
    cloud_ramp.color_ramp.elements[0].position = 0.35
    cloud_ramp.color_ramp.elements[0].color = [0.62, 0.62, 0.63, 1.0]
    cloud_ramp.color_ramp.elements[1].position = 0.7
    cloud_ramp.color_ramp.elements[1].color = [0.86, 0.86, 0.85, 1.0]
    veins.inputs['Scale'].default_value = 1.1
    veins.inputs['Detail'].default_value = 4.0
    veins.inputs['Roughness'].default_value = 0.62
    veins.inputs['Distortion'].default_value = 0.5
    vein_ramp.color_ramp.elements[0].position = 0.49
    vein_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    vein_ramp.color_ramp.elements[1].position = 0.51
    vein_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    stop = vein_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.85, 0.85, 0.85, 1.0]
    fine.inputs['Scale'].default_value = 3.5
    fine.inputs['Detail'].default_value = 5.0
    fine.inputs['Roughness'].default_value = 0.65
    fine.inputs['Distortion'].default_value = 0.8
    fine_ramp.color_ramp.elements[0].position = 0.496
    fine_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    fine_ramp.color_ramp.elements[1].position = 0.504
    fine_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    stop = fine_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.45, 0.45, 0.45, 1.0]
    vein_mix.inputs['B'].default_value = [0.25, 0.26, 0.28, 1.0]
    grain.inputs['Scale'].default_value = 90.0
    grain.inputs['Detail'].default_value = 2.0
    grain_ramp.color_ramp.elements[0].position = 0.35
    grain_ramp.color_ramp.elements[0].color = [0.5, 0.5, 0.51, 1.0]
    grain_ramp.color_ramp.elements[1].position = 0.65
    grain_ramp.color_ramp.elements[1].color = [0.95, 0.95, 0.94, 1.0]
    grain_mix.inputs['Factor'].default_value = 0.2
    rough.inputs['To Min'].default_value = 0.15
    rough.inputs['To Max'].default_value = 0.25
    bsdf.inputs['Subsurface Weight'].default_value = 0.15
    bsdf.inputs['Subsurface Scale'].default_value = 0.01
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.05
    bump.inputs['Distance'].default_value = 0.001

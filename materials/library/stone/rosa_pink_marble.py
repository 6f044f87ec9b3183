# matfarm: dialect=named blender=5.0
# family: stone
# name: Rosa Pink Marble
# tags: stone, marble, pink, rosa, rose, soft veins, cloudy, polished, floor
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
    vein_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    vein_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], clouds.inputs['Vector'])
    links.new(mapping.outputs['Vector'], veins.inputs['Vector'])
    links.new(clouds.outputs['Fac'], cloud_ramp.inputs['Fac'])
    links.new(veins.outputs['Fac'], vein_ramp.inputs['Fac'])
    links.new(vein_ramp.outputs['Alpha'], vein_mix.inputs['Factor'])
    links.new(cloud_ramp.outputs['Color'], vein_mix.inputs['A'])
    links.new(vein_ramp.outputs['Color'], vein_mix.inputs['B'])
    links.new(vein_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(clouds.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(vein_ramp.outputs['Alpha'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Rotation'].default_value = [0.0, 0.0, -0.5]
    mapping.inputs['Scale'].default_value = [1.0, 2.2, 1.0]
    clouds.inputs['Scale'].default_value = 2.5
    clouds.inputs['Detail'].default_value = 8.0
    clouds.inputs['Roughness'].default_value = 0.6
    clouds.inputs['Distortion'].default_value = 0.6
    cloud_ramp.color_ramp.elements[0].position = 0.3
    cloud_ramp.color_ramp.elements[0].color = [0.48, 0.24, 0.2, 1.0]
    cloud_ramp.color_ramp.elements[1].position = 0.72
    cloud_ramp.color_ramp.elements[1].color = [0.72, 0.46, 0.4, 1.0]
    stop = cloud_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.62, 0.34, 0.29, 1.0]
    veins.inputs['Scale'].default_value = 1.2
    veins.inputs['Detail'].default_value = 6.0
    veins.inputs['Roughness'].default_value = 0.55
    veins.inputs['Distortion'].default_value = 0.8
    vein_ramp.color_ramp.elements[0].position = 0.47
    vein_ramp.color_ramp.elements[0].color = [0.55, 0.45, 0.43, 0.0]
    vein_ramp.color_ramp.elements[1].position = 0.53
    vein_ramp.color_ramp.elements[1].color = [0.55, 0.45, 0.43, 0.0]
    stop = vein_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.8, 0.72, 0.7, 1.0]
    stop.alpha = 1.0
    rough.inputs['To Min'].default_value = 0.1
    rough.inputs['To Max'].default_value = 0.2
    bsdf.inputs['Subsurface Weight'].default_value = 0.1
    bsdf.inputs['Subsurface Scale'].default_value = 0.01
    bump.inputs['Strength'].default_value = 0.05
    bump.inputs['Distance'].default_value = 0.001

# matfarm: dialect=named blender=5.0
# family: stone
# name: Verde Green Marble
# tags: stone, marble, green, dark green, verde, white veins, network, polished, serpentine
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp_noise = nodes.new('ShaderNodeTexNoise')
    warp = nodes.new('ShaderNodeMix')
    cracks = nodes.new('ShaderNodeTexVoronoi')
    crack_ramp = nodes.new('ShaderNodeValToRGB')
    fine = nodes.new('ShaderNodeTexVoronoi')
    fine_ramp = nodes.new('ShaderNodeValToRGB')
    veins = nodes.new('ShaderNodeMath')
    body = nodes.new('ShaderNodeTexNoise')
    body_ramp = nodes.new('ShaderNodeValToRGB')
    vein_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    warp.data_type = 'VECTOR'
    cracks.feature = 'DISTANCE_TO_EDGE'
    fine.feature = 'DISTANCE_TO_EDGE'
    veins.operation = 'MAXIMUM'
    vein_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], warp_noise.inputs['Vector'])
    links.new(coords.outputs['Object'], warp.inputs['A'])
    links.new(warp_noise.outputs['Color'], warp.inputs['B'])
    links.new(warp.outputs['Result'], cracks.inputs['Vector'])
    links.new(warp.outputs['Result'], fine.inputs['Vector'])
    links.new(cracks.outputs['Distance'], crack_ramp.inputs['Fac'])
    links.new(fine.outputs['Distance'], fine_ramp.inputs['Fac'])
    links.new(crack_ramp.outputs['Color'], veins.inputs['Value'])
    links.new(fine_ramp.outputs['Color'], veins.inputs['Value_001'])
    links.new(warp.outputs['Result'], body.inputs['Vector'])
    links.new(body.outputs['Fac'], body_ramp.inputs['Fac'])
    links.new(veins.outputs['Value'], vein_mix.inputs['Factor'])
    links.new(body_ramp.outputs['Color'], vein_mix.inputs['A'])
    links.new(vein_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(veins.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp_noise.inputs['Scale'].default_value = 1.5
    warp_noise.inputs['Detail'].default_value = 6.0
    warp.inputs['Factor'].default_value = 0.35
    cracks.inputs['Scale'].default_value = 2.5
    crack_ramp.color_ramp.elements[0].position = 0.0
    crack_ramp.color_ramp.elements[0].color = [1.0, 1.0, 1.0, 1.0]
    crack_ramp.color_ramp.elements[1].position = 0.02
    crack_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    fine.inputs['Scale'].default_value = 7.0
    fine_ramp.color_ramp.elements[0].position = 0.0
    fine_ramp.color_ramp.elements[0].color = [0.55, 0.55, 0.55, 1.0]
    fine_ramp.color_ramp.elements[1].position = 0.015
    fine_ramp.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    body.inputs['Scale'].default_value = 4.0
    body.inputs['Detail'].default_value = 8.0
    body.inputs['Roughness'].default_value = 0.65
    body_ramp.color_ramp.elements[0].position = 0.3
    body_ramp.color_ramp.elements[0].color = [0.005, 0.03, 0.015, 1.0]
    body_ramp.color_ramp.elements[1].position = 0.7
    body_ramp.color_ramp.elements[1].color = [0.03, 0.11, 0.06, 1.0]
    vein_mix.inputs['B'].default_value = [0.55, 0.6, 0.55, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.1
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.04
    bump.inputs['Distance'].default_value = 0.001

# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Raku Crackle with Copper Flash
# tags: ceramic, raku, crackle, white, black lines, smoked, copper, iridescent, pottery, glossy
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp_noise = nodes.new('ShaderNodeTexNoise')
    warp = nodes.new('ShaderNodeMix')
    big_cracks = nodes.new('ShaderNodeTexVoronoi')
    small_cracks = nodes.new('ShaderNodeTexVoronoi')
    cracks = nodes.new('ShaderNodeMath')
    crack_mask = nodes.new('ShaderNodeMapRange')
    smoke = nodes.new('ShaderNodeTexNoise')
    flash = nodes.new('ShaderNodeValToRGB')
    glaze = nodes.new('ShaderNodeMix')
    metal_amt = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp.data_type = 'VECTOR'
    big_cracks.feature = 'DISTANCE_TO_EDGE'
    small_cracks.feature = 'DISTANCE_TO_EDGE'
    cracks.operation = 'MINIMUM'
    glaze.data_type = 'RGBA'

    links.new(coords.outputs['Object'], warp_noise.inputs['Vector'])
    links.new(coords.outputs['Object'], warp.inputs['A'])
    links.new(warp_noise.outputs['Color'], warp.inputs['B'])
    links.new(warp.outputs['Result'], big_cracks.inputs['Vector'])
    links.new(warp.outputs['Result'], small_cracks.inputs['Vector'])
    links.new(big_cracks.outputs['Distance'], cracks.inputs['Value'])
    links.new(small_cracks.outputs['Distance'], cracks.inputs['Value_001'])
    links.new(cracks.outputs['Value'], crack_mask.inputs['Value'])
    links.new(coords.outputs['Object'], smoke.inputs['Vector'])
    links.new(smoke.outputs['Fac'], flash.inputs['Fac'])
    links.new(crack_mask.outputs['Result'], glaze.inputs['Factor'])
    links.new(flash.outputs['Color'], glaze.inputs['A'])
    links.new(glaze.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(smoke.outputs['Fac'], metal_amt.inputs['Value'])
    links.new(metal_amt.outputs['Result'], bsdf.inputs['Metallic'])
    links.new(crack_mask.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp_noise.inputs['Scale'].default_value = 5.0
    warp_noise.inputs['Detail'].default_value = 3.0
    warp.inputs['Factor'].default_value = 0.05
    big_cracks.inputs['Scale'].default_value = 9.0
    small_cracks.inputs['Scale'].default_value = 26.0
    crack_mask.inputs['From Min'].default_value = 0.012
    crack_mask.inputs['From Max'].default_value = 0.0
    smoke.inputs['Scale'].default_value = 2.5
    smoke.inputs['Detail'].default_value = 6.0
    flash.color_ramp.elements[0].position = 0.35
    flash.color_ramp.elements[0].color = [0.62, 0.6, 0.56, 1.0]
    flash.color_ramp.elements[1].position = 0.78
    flash.color_ramp.elements[1].color = [0.45, 0.16, 0.06, 1.0]
    stop = flash.color_ramp.elements.new(0.62)
    stop.color = [0.3, 0.32, 0.34, 1.0]
    stop = flash.color_ramp.elements.new(0.9)
    stop.color = [0.1, 0.25, 0.3, 1.0]
    glaze.inputs['B'].default_value = [0.01, 0.01, 0.01, 1.0]
    metal_amt.inputs['From Min'].default_value = 0.6
    metal_amt.inputs['From Max'].default_value = 0.8
    bsdf.inputs['Roughness'].default_value = 0.15
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = -0.001

# matfarm: dialect=named blender=5.0
# family: organic
# name: Autumn Leaf Litter
# tags: organic, leaves, leaf litter, autumn, fallen, forest floor, brown, orange, ground
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    drift = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    leaves = nodes.new('ShaderNodeTexVoronoi')
    leaf_edges = nodes.new('ShaderNodeTexVoronoi')
    leaf_colour = nodes.new('ShaderNodeValToRGB')
    curl = nodes.new('ShaderNodeMapRange')
    curl_ramp = nodes.new('ShaderNodeValToRGB')
    curl_mix = nodes.new('ShaderNodeMix')
    gap = nodes.new('ShaderNodeMapRange')
    gap_mix = nodes.new('ShaderNodeMix')
    veins = nodes.new('ShaderNodeTexWave')
    vein_line = nodes.new('ShaderNodeMapRange')
    creases = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'RGBA'
    warp_mix.blend_type = 'LINEAR_LIGHT'
    leaf_edges.feature = 'DISTANCE_TO_EDGE'
    curl_mix.data_type = 'RGBA'
    curl_mix.blend_type = 'MULTIPLY'
    gap_mix.data_type = 'RGBA'
    veins.wave_type = 'BANDS'
    veins.wave_profile = 'SAW'
    veins.bands_direction = 'DIAGONAL'
    creases.operation = 'MAXIMUM'
    height.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], drift.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(drift.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], leaves.inputs['Vector'])
    links.new(warp_mix.outputs['Result'], leaf_edges.inputs['Vector'])
    links.new(leaves.outputs['Color'], leaf_colour.inputs['Fac'])
    links.new(leaves.outputs['Distance'], curl.inputs['Value'])
    links.new(curl.outputs['Result'], curl_ramp.inputs['Fac'])
    links.new(leaf_colour.outputs['Color'], curl_mix.inputs['A'])
    links.new(curl_ramp.outputs['Color'], curl_mix.inputs['B'])
    links.new(leaf_edges.outputs['Distance'], gap.inputs['Value'])
    links.new(gap.outputs['Result'], gap_mix.inputs['Factor'])
    links.new(curl_mix.outputs['Result'], gap_mix.inputs['A'])
    links.new(warp_mix.outputs['Result'], veins.inputs['Vector'])
    links.new(veins.outputs['Fac'], vein_line.inputs['Value'])
    links.new(gap.outputs['Result'], creases.inputs['Value'])
    links.new(vein_line.outputs['Result'], creases.inputs['Value_001'])
    links.new(curl.outputs['Result'], height.inputs['Value'])
    links.new(creases.outputs['Value'], height.inputs['Value_001'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(gap_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    drift.inputs['Scale'].default_value = 8.0
    drift.inputs['Detail'].default_value = 3.0
    drift.inputs['Roughness'].default_value = 0.5
    warp_mix.inputs['Factor'].default_value = 0.08
    leaves.inputs['Scale'].default_value = 10.0
    leaves.inputs['Randomness'].default_value = 1.0
    leaf_edges.inputs['Scale'].default_value = 10.0
    leaf_edges.inputs['Randomness'].default_value = 1.0
    leaf_colour.color_ramp.elements[0].position = 0.0
    leaf_colour.color_ramp.elements[0].color = [0.102, 0.034, 0.009, 1.0]
    leaf_colour.color_ramp.elements[1].position = 0.25
    leaf_colour.color_ramp.elements[1].color = [0.27, 0.068, 0.012, 1.0]
    stop = leaf_colour.color_ramp.elements.new(0.45)
    stop.color = [0.352, 0.162, 0.025, 1.0]
    stop = leaf_colour.color_ramp.elements.new(0.6)
    stop.color = [0.147, 0.102, 0.023, 1.0]
    stop = leaf_colour.color_ramp.elements.new(0.8)
    stop.color = [0.323, 0.042, 0.009, 1.0]
    stop = leaf_colour.color_ramp.elements.new(0.95)
    stop.color = [0.048, 0.023, 0.009, 1.0]
    curl.inputs['From Min'].default_value = 0.0
    curl.inputs['From Max'].default_value = 0.6
    curl.inputs['To Min'].default_value = 1.0
    curl.inputs['To Max'].default_value = 0.6
    curl_ramp.color_ramp.elements[0].position = 0.6
    curl_ramp.color_ramp.elements[0].color = [0.091, 0.091, 0.091, 1.0]
    curl_ramp.color_ramp.elements[1].position = 1.0
    curl_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    curl_mix.inputs['Factor'].default_value = 1.0
    gap.inputs['From Min'].default_value = 0.0
    gap.inputs['From Max'].default_value = 0.04
    gap.inputs['To Min'].default_value = 1.0
    gap.inputs['To Max'].default_value = 0.0
    gap_mix.inputs['B'].default_value = [0.01, 0.006, 0.003, 1.0]
    veins.inputs['Scale'].default_value = 20.0
    veins.inputs['Distortion'].default_value = 2.0
    veins.inputs['Detail'].default_value = 0.0
    veins.inputs['Detail Scale'].default_value = 1.0
    veins.inputs['Detail Roughness'].default_value = 0.5
    vein_line.inputs['From Min'].default_value = 0.95
    vein_line.inputs['From Max'].default_value = 1.0
    vein_line.inputs['To Min'].default_value = 0.0
    vein_line.inputs['To Max'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.01
    bsdf.inputs['Roughness'].default_value = 0.75
    bsdf.inputs['Specular IOR Level'].default_value = 0.35

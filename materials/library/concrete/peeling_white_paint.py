# matfarm: dialect=named blender=5.0
# family: concrete
# name: Peeling White Paint
# tags: paint, peeling, flaking, white, old, concrete, weathered, cracked
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    drift = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    cracks = nodes.new('ShaderNodeTexVoronoi')
    flake = nodes.new('ShaderNodeTexNoise')
    gone = nodes.new('ShaderNodeMapRange')
    crack = nodes.new('ShaderNodeMapRange')
    bare = nodes.new('ShaderNodeMath')
    wall = nodes.new('ShaderNodeTexNoise')
    under_ramp = nodes.new('ShaderNodeValToRGB')
    paint_ramp = nodes.new('ShaderNodeValToRGB')
    peel_mix = nodes.new('ShaderNodeMix')
    curl = nodes.new('ShaderNodeMapRange')
    paint_layer = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'RGBA'
    warp_mix.blend_type = 'LINEAR_LIGHT'
    cracks.feature = 'DISTANCE_TO_EDGE'
    bare.operation = 'MAXIMUM'
    peel_mix.data_type = 'RGBA'
    paint_layer.operation = 'SUBTRACT'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], drift.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(drift.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], cracks.inputs['Vector'])
    links.new(coords.outputs['Object'], flake.inputs['Vector'])
    links.new(flake.outputs['Fac'], gone.inputs['Value'])
    links.new(cracks.outputs['Distance'], crack.inputs['Value'])
    links.new(gone.outputs['Result'], bare.inputs['Value'])
    links.new(crack.outputs['Result'], bare.inputs['Value_001'])
    links.new(coords.outputs['Object'], wall.inputs['Vector'])
    links.new(wall.outputs['Fac'], under_ramp.inputs['Fac'])
    links.new(drift.outputs['Fac'], paint_ramp.inputs['Fac'])
    links.new(bare.outputs['Value'], peel_mix.inputs['Factor'])
    links.new(paint_ramp.outputs['Color'], peel_mix.inputs['A'])
    links.new(under_ramp.outputs['Color'], peel_mix.inputs['B'])
    links.new(cracks.outputs['Distance'], curl.inputs['Value'])
    links.new(bare.outputs['Value'], paint_layer.inputs['Value_001'])
    links.new(curl.outputs['Result'], height.inputs['Value'])
    links.new(paint_layer.outputs['Value'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(peel_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    drift.inputs['Scale'].default_value = 5.0
    drift.inputs['Detail'].default_value = 3.0
    drift.inputs['Roughness'].default_value = 0.5
    warp_mix.inputs['Factor'].default_value = 0.04
    cracks.inputs['Scale'].default_value = 18.0
    cracks.inputs['Randomness'].default_value = 1.0
    flake.inputs['Scale'].default_value = 4.0
    flake.inputs['Detail'].default_value = 6.0
    flake.inputs['Roughness'].default_value = 0.6
    gone.inputs['From Min'].default_value = 0.55
    gone.inputs['From Max'].default_value = 0.57
    gone.inputs['To Min'].default_value = 0.0
    gone.inputs['To Max'].default_value = 1.0
    crack.inputs['From Min'].default_value = 0.0
    crack.inputs['From Max'].default_value = 0.04
    crack.inputs['To Min'].default_value = 1.0
    crack.inputs['To Max'].default_value = 0.0
    wall.inputs['Scale'].default_value = 30.0
    wall.inputs['Detail'].default_value = 5.0
    wall.inputs['Roughness'].default_value = 0.5
    under_ramp.color_ramp.elements[0].position = 0.3
    under_ramp.color_ramp.elements[0].color = [0.112, 0.105, 0.091, 1.0]
    under_ramp.color_ramp.elements[1].position = 0.7
    under_ramp.color_ramp.elements[1].color = [0.209, 0.195, 0.168, 1.0]
    paint_ramp.color_ramp.elements[0].position = 0.3
    paint_ramp.color_ramp.elements[0].color = [0.624, 0.591, 0.527, 1.0]
    paint_ramp.color_ramp.elements[1].position = 0.7
    paint_ramp.color_ramp.elements[1].color = [0.73, 0.701, 0.631, 1.0]
    curl.inputs['From Min'].default_value = 0.04
    curl.inputs['From Max'].default_value = 0.1
    curl.inputs['To Min'].default_value = 1.0
    curl.inputs['To Max'].default_value = 0.0
    paint_layer.inputs['Value'].default_value = 1.0
    height.inputs['Value_001'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.8
    bsdf.inputs['Specular IOR Level'].default_value = 0.35

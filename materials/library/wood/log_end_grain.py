# matfarm: dialect=named blender=5.0
# family: wood
# name: Sawn Log End Grain
# tags: wood, end grain, log, tree rings, cross section, slice, cracks, natural
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    wobble = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    rings = nodes.new('ShaderNodeTexWave')
    latewood = nodes.new('ShaderNodeMapRange')
    log_size = nodes.new('ShaderNodeMapping')
    centre = nodes.new('ShaderNodeTexGradient')
    heartwood = nodes.new('ShaderNodeMapRange')
    heart_mix = nodes.new('ShaderNodeMix')
    ring_amount = nodes.new('ShaderNodeMath')
    ring_mix = nodes.new('ShaderNodeMix')
    bark = nodes.new('ShaderNodeMapRange')
    bark_mix = nodes.new('ShaderNodeMix')
    angle = nodes.new('ShaderNodeTexGradient')
    spoke_count = nodes.new('ShaderNodeMath')
    spokes = nodes.new('ShaderNodeMath')
    crack_line = nodes.new('ShaderNodeMapRange')
    crack_reach = nodes.new('ShaderNodeMapRange')
    crack = nodes.new('ShaderNodeMath')
    crack_mix = nodes.new('ShaderNodeMix')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'RGBA'
    warp_mix.blend_type = 'LINEAR_LIGHT'
    rings.wave_type = 'RINGS'
    rings.wave_profile = 'SAW'
    rings.rings_direction = 'Z'
    centre.gradient_type = 'SPHERICAL'
    heart_mix.data_type = 'RGBA'
    ring_amount.operation = 'MULTIPLY'
    ring_mix.data_type = 'RGBA'
    bark_mix.data_type = 'RGBA'
    angle.gradient_type = 'RADIAL'
    spoke_count.operation = 'MULTIPLY'
    spokes.operation = 'FRACT'
    crack.operation = 'MULTIPLY'
    crack_mix.data_type = 'RGBA'
    relief.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], wobble.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(wobble.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], rings.inputs['Vector'])
    links.new(rings.outputs['Fac'], latewood.inputs['Value'])
    links.new(coords.outputs['Object'], log_size.inputs['Vector'])
    links.new(log_size.outputs['Vector'], centre.inputs['Vector'])
    links.new(centre.outputs['Fac'], heartwood.inputs['Value'])
    links.new(heartwood.outputs['Result'], heart_mix.inputs['Factor'])
    links.new(latewood.outputs['Result'], ring_amount.inputs['Value'])
    links.new(ring_amount.outputs['Value'], ring_mix.inputs['Factor'])
    links.new(heart_mix.outputs['Result'], ring_mix.inputs['A'])
    links.new(centre.outputs['Fac'], bark.inputs['Value'])
    links.new(bark.outputs['Result'], bark_mix.inputs['Factor'])
    links.new(ring_mix.outputs['Result'], bark_mix.inputs['A'])
    links.new(warp_mix.outputs['Result'], angle.inputs['Vector'])
    links.new(angle.outputs['Fac'], spoke_count.inputs['Value'])
    links.new(spoke_count.outputs['Value'], spokes.inputs['Value'])
    links.new(spokes.outputs['Value'], crack_line.inputs['Value'])
    links.new(centre.outputs['Fac'], crack_reach.inputs['Value'])
    links.new(crack_line.outputs['Result'], crack.inputs['Value'])
    links.new(crack_reach.outputs['Result'], crack.inputs['Value_001'])
    links.new(crack.outputs['Value'], crack_mix.inputs['Factor'])
    links.new(bark_mix.outputs['Result'], crack_mix.inputs['A'])
    links.new(latewood.outputs['Result'], relief.inputs['Value'])
    links.new(crack.outputs['Value'], relief.inputs['Value_001'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(crack_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    wobble.inputs['Scale'].default_value = 2.0
    wobble.inputs['Detail'].default_value = 3.0
    wobble.inputs['Roughness'].default_value = 0.5
    warp_mix.inputs['Factor'].default_value = 0.04
    rings.inputs['Scale'].default_value = 14.0
    rings.inputs['Distortion'].default_value = 1.5
    rings.inputs['Detail'].default_value = 2.0
    rings.inputs['Detail Scale'].default_value = 1.0
    rings.inputs['Detail Roughness'].default_value = 0.5
    latewood.inputs['From Min'].default_value = 0.7
    latewood.inputs['From Max'].default_value = 0.95
    latewood.inputs['To Min'].default_value = 0.0
    latewood.inputs['To Max'].default_value = 1.0
    log_size.inputs['Scale'].default_value = [0.72, 0.72, 0.72]
    heartwood.inputs['From Min'].default_value = 0.4
    heartwood.inputs['From Max'].default_value = 0.55
    heartwood.inputs['To Min'].default_value = 0.0
    heartwood.inputs['To Max'].default_value = 1.0
    heart_mix.inputs['A'].default_value = [0.687, 0.468, 0.231, 1.0]
    heart_mix.inputs['B'].default_value = [0.366, 0.144, 0.042, 1.0]
    ring_amount.inputs['Value_001'].default_value = 0.6
    ring_mix.inputs['B'].default_value = [0.156, 0.048, 0.012, 1.0]
    bark.inputs['From Min'].default_value = 0.07
    bark.inputs['From Max'].default_value = 0.1
    bark.inputs['To Min'].default_value = 1.0
    bark.inputs['To Max'].default_value = 0.0
    bark_mix.inputs['B'].default_value = [0.042, 0.023, 0.013, 1.0]
    spoke_count.inputs['Value_001'].default_value = 7.0
    crack_line.inputs['From Min'].default_value = 0.0
    crack_line.inputs['From Max'].default_value = 0.012
    crack_line.inputs['To Min'].default_value = 1.0
    crack_line.inputs['To Max'].default_value = 0.0
    crack_reach.inputs['From Min'].default_value = 0.5
    crack_reach.inputs['From Max'].default_value = 0.8
    crack_reach.inputs['To Min'].default_value = 0.0
    crack_reach.inputs['To Max'].default_value = 1.0
    crack_mix.inputs['B'].default_value = [0.013, 0.006, 0.003, 1.0]
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.8
    bsdf.inputs['Specular IOR Level'].default_value = 0.4

# matfarm: dialect=named blender=5.0
# family: organic
# name: Oak Bark
# tags: organic, bark, oak, tree, furrowed, ridges, grey, brown, rough
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    drift = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    plate_stretch = nodes.new('ShaderNodeMapping')
    plates = nodes.new('ShaderNodeTexVoronoi')
    ridge = nodes.new('ShaderNodeMapRange')
    crust = nodes.new('ShaderNodeTexNoise')
    round_top = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    bark_ramp = nodes.new('ShaderNodeValToRGB')
    lichen = nodes.new('ShaderNodeTexNoise')
    lichen_mask = nodes.new('ShaderNodeMapRange')
    lichen_patch = nodes.new('ShaderNodeMath')
    lichen_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'RGBA'
    warp_mix.blend_type = 'LINEAR_LIGHT'
    plates.feature = 'DISTANCE_TO_EDGE'
    round_top.operation = 'POWER'
    height.operation = 'MULTIPLY_ADD'
    lichen_patch.operation = 'MULTIPLY'
    lichen_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], drift.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(drift.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], plate_stretch.inputs['Vector'])
    links.new(plate_stretch.outputs['Vector'], plates.inputs['Vector'])
    links.new(plates.outputs['Distance'], ridge.inputs['Value'])
    links.new(coords.outputs['Object'], crust.inputs['Vector'])
    links.new(ridge.outputs['Result'], round_top.inputs['Value'])
    links.new(crust.outputs['Fac'], height.inputs['Value'])
    links.new(round_top.outputs['Value'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bark_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], lichen.inputs['Vector'])
    links.new(lichen.outputs['Fac'], lichen_mask.inputs['Value'])
    links.new(lichen_mask.outputs['Result'], lichen_patch.inputs['Value'])
    links.new(ridge.outputs['Result'], lichen_patch.inputs['Value_001'])
    links.new(lichen_patch.outputs['Value'], lichen_mix.inputs['Factor'])
    links.new(bark_ramp.outputs['Color'], lichen_mix.inputs['A'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(lichen_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    drift.inputs['Scale'].default_value = 4.0
    drift.inputs['Detail'].default_value = 4.0
    drift.inputs['Roughness'].default_value = 0.5
    warp_mix.inputs['Factor'].default_value = 0.06
    plate_stretch.inputs['Scale'].default_value = [1.0, 0.25, 1.0]
    plates.inputs['Scale'].default_value = 6.0
    plates.inputs['Randomness'].default_value = 1.0
    ridge.inputs['From Min'].default_value = 0.0
    ridge.inputs['From Max'].default_value = 0.45
    ridge.inputs['To Min'].default_value = 0.0
    ridge.inputs['To Max'].default_value = 1.0
    crust.inputs['Scale'].default_value = 40.0
    crust.inputs['Detail'].default_value = 8.0
    crust.inputs['Roughness'].default_value = 0.65
    round_top.inputs['Value_001'].default_value = 1.5
    height.inputs['Value_001'].default_value = 0.3
    bark_ramp.color_ramp.elements[0].position = 0.1
    bark_ramp.color_ramp.elements[0].color = [0.006, 0.004, 0.003, 1.0]
    bark_ramp.color_ramp.elements[1].position = 0.4
    bark_ramp.color_ramp.elements[1].color = [0.042, 0.032, 0.023, 1.0]
    stop = bark_ramp.color_ramp.elements.new(0.9)
    stop.color = [0.156, 0.133, 0.105, 1.0]
    lichen.inputs['Scale'].default_value = 3.0
    lichen.inputs['Detail'].default_value = 5.0
    lichen.inputs['Roughness'].default_value = 0.5
    lichen_mask.inputs['From Min'].default_value = 0.62
    lichen_mask.inputs['From Max'].default_value = 0.7
    lichen_mask.inputs['To Min'].default_value = 0.0
    lichen_mask.inputs['To Max'].default_value = 0.7
    lichen_mix.inputs['B'].default_value = [0.159, 0.195, 0.091, 1.0]
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.02
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3

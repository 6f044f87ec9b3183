# matfarm: dialect=named blender=5.0
# family: stone
# name: Buff Sandstone
# tags: stone, sandstone, beige, buff, yellow, bedding lines, grainy, matte, sedimentary, wall
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    bedding = nodes.new('ShaderNodeTexWave')
    bed_ramp = nodes.new('ShaderNodeValToRGB')
    grains = nodes.new('ShaderNodeTexWhiteNoise')
    grain_mix = nodes.new('ShaderNodeMix')
    iron = nodes.new('ShaderNodeTexNoise')
    iron_ramp = nodes.new('ShaderNodeValToRGB')
    iron_mix = nodes.new('ShaderNodeMix')
    sand_bump = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    bedding.wave_type = 'BANDS'
    bedding.bands_direction = 'Y'
    bedding.wave_profile = 'SIN'
    grain_mix.data_type = 'RGBA'
    grain_mix.blend_type = 'OVERLAY'
    iron_mix.data_type = 'RGBA'
    iron_mix.blend_type = 'MULTIPLY'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], bedding.inputs['Vector'])
    links.new(bedding.outputs['Fac'], bed_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], grains.inputs['Vector'])
    links.new(bed_ramp.outputs['Color'], grain_mix.inputs['A'])
    links.new(grains.outputs['Color'], grain_mix.inputs['B'])
    links.new(coords.outputs['Object'], iron.inputs['Vector'])
    links.new(iron.outputs['Fac'], iron_ramp.inputs['Fac'])
    links.new(grain_mix.outputs['Result'], iron_mix.inputs['A'])
    links.new(iron_ramp.outputs['Color'], iron_mix.inputs['B'])
    links.new(iron_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(coords.outputs['Object'], sand_bump.inputs['Vector'])
    links.new(sand_bump.outputs['Fac'], height.inputs['Value'])
    links.new(bedding.outputs['Fac'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    bedding.inputs['Scale'].default_value = 1.5
    bedding.inputs['Distortion'].default_value = 7.0
    bedding.inputs['Detail'].default_value = 6.0
    bedding.inputs['Detail Roughness'].default_value = 0.6
    bed_ramp.color_ramp.elements[0].position = 0.2
    bed_ramp.color_ramp.elements[0].color = [0.3, 0.19, 0.09, 1.0]
    bed_ramp.color_ramp.elements[1].position = 0.9
    bed_ramp.color_ramp.elements[1].color = [0.38, 0.25, 0.13, 1.0]
    stop = bed_ramp.color_ramp.elements.new(0.55)
    stop.color = [0.34, 0.22, 0.11, 1.0]
    grain_mix.inputs['Factor'].default_value = 0.2
    iron.inputs['Scale'].default_value = 3.0
    iron.inputs['Detail'].default_value = 6.0
    iron_ramp.color_ramp.elements[0].position = 0.55
    iron_ramp.color_ramp.elements[0].color = [1.0, 1.0, 1.0, 1.0]
    iron_ramp.color_ramp.elements[1].position = 0.8
    iron_ramp.color_ramp.elements[1].color = [0.8, 0.62, 0.48, 1.0]
    iron_mix.inputs['Factor'].default_value = 1.0
    sand_bump.inputs['Scale'].default_value = 180.0
    sand_bump.inputs['Detail'].default_value = 3.0
    height.inputs['Value_001'].default_value = 0.3
    bsdf.inputs['Roughness'].default_value = 0.92
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.004

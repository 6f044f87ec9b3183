# matfarm: dialect=named blender=5.0
# family: stone
# name: Bardiglio Grey Marble
# tags: stone, marble, grey, blue grey, bardiglio, banded, stripes, honed, floor
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    bands = nodes.new('ShaderNodeTexWave')
    band_ramp = nodes.new('ShaderNodeValToRGB')
    mottle = nodes.new('ShaderNodeTexNoise')
    mottle_mix = nodes.new('ShaderNodeMix')
    streak = nodes.new('ShaderNodeTexWave')
    streak_ramp = nodes.new('ShaderNodeValToRGB')
    streak_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    bands.wave_type = 'BANDS'
    bands.bands_direction = 'Y'
    bands.wave_profile = 'SIN'
    mottle_mix.data_type = 'RGBA'
    mottle_mix.blend_type = 'OVERLAY'
    streak.wave_type = 'BANDS'
    streak.bands_direction = 'Y'
    streak.wave_profile = 'SAW'
    streak_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], bands.inputs['Vector'])
    links.new(bands.outputs['Fac'], band_ramp.inputs['Fac'])
    links.new(mapping.outputs['Vector'], mottle.inputs['Vector'])
    links.new(band_ramp.outputs['Color'], mottle_mix.inputs['A'])
    links.new(mottle.outputs['Color'], mottle_mix.inputs['B'])
    links.new(mapping.outputs['Vector'], streak.inputs['Vector'])
    links.new(streak.outputs['Fac'], streak_ramp.inputs['Fac'])
    links.new(streak_ramp.outputs['Alpha'], streak_mix.inputs['Factor'])
    links.new(mottle_mix.outputs['Result'], streak_mix.inputs['A'])
    links.new(streak_ramp.outputs['Color'], streak_mix.inputs['B'])
    links.new(streak_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bands.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(streak_ramp.outputs['Alpha'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Rotation'].default_value = [0.0, 0.0, 0.25]
    bands.inputs['Scale'].default_value = 1.2
    bands.inputs['Distortion'].default_value = 8.0
    bands.inputs['Detail'].default_value = 5.0
    bands.inputs['Detail Scale'].default_value = 1.0
    band_ramp.color_ramp.elements[0].position = 0.2
    band_ramp.color_ramp.elements[0].color = [0.16, 0.17, 0.19, 1.0]
    band_ramp.color_ramp.elements[1].position = 0.85
    band_ramp.color_ramp.elements[1].color = [0.28, 0.29, 0.31, 1.0]
    mottle.inputs['Scale'].default_value = 8.0
    mottle.inputs['Detail'].default_value = 6.0
    mottle_mix.inputs['Factor'].default_value = 0.25
    streak.inputs['Scale'].default_value = 2.0
    streak.inputs['Distortion'].default_value = 9.0
    streak.inputs['Detail'].default_value = 6.0
    streak_ramp.color_ramp.elements[0].position = 0.9
    streak_ramp.color_ramp.elements[0].color = [0.05, 0.055, 0.065, 0.0]
    streak_ramp.color_ramp.elements[1].position = 0.97
    streak_ramp.color_ramp.elements[1].color = [0.05, 0.055, 0.065, 1.0]
    rough.inputs['To Min'].default_value = 0.28
    rough.inputs['To Max'].default_value = 0.36
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.05
    bump.inputs['Distance'].default_value = 0.001

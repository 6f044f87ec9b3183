# matfarm: dialect=named blender=5.0
# family: ground
# name: Golden Desert Sand
# tags: ground, sand, yellow, golden, orange, desert, dunes, wind ripples, fine, warm
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    ripples = nodes.new('ShaderNodeTexWave')
    crest = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    sand_ramp = nodes.new('ShaderNodeValToRGB')
    grains = nodes.new('ShaderNodeTexWhiteNoise')
    grain_mix = nodes.new('ShaderNodeMix')
    crest_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    ripples.wave_type = 'BANDS'
    ripples.bands_direction = 'DIAGONAL'
    ripples.wave_profile = 'SAW'
    crest.operation = 'POWER'
    grain_mix.data_type = 'RGBA'
    grain_mix.blend_type = 'OVERLAY'
    crest_mix.data_type = 'RGBA'
    crest_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], ripples.inputs['Vector'])
    links.new(ripples.outputs['Fac'], crest.inputs['Value'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], sand_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], grains.inputs['Vector'])
    links.new(sand_ramp.outputs['Color'], grain_mix.inputs['A'])
    links.new(grains.outputs['Color'], grain_mix.inputs['B'])
    links.new(grain_mix.outputs['Result'], crest_mix.inputs['A'])
    links.new(crest.outputs['Value'], crest_mix.inputs['B'])
    links.new(crest_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(crest.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    ripples.inputs['Scale'].default_value = 7.0
    ripples.inputs['Distortion'].default_value = 4.0
    ripples.inputs['Detail'].default_value = 3.0
    ripples.inputs['Detail Scale'].default_value = 1.0
    crest.inputs['Value_001'].default_value = 0.6
    tone.inputs['Scale'].default_value = 2.0
    tone.inputs['Detail'].default_value = 5.0
    sand_ramp.color_ramp.elements[0].position = 0.3
    sand_ramp.color_ramp.elements[0].color = [0.36, 0.18, 0.05, 1.0]
    sand_ramp.color_ramp.elements[1].position = 0.7
    sand_ramp.color_ramp.elements[1].color = [0.5, 0.28, 0.09, 1.0]
    grain_mix.inputs['Factor'].default_value = 0.12
    crest_mix.inputs['Factor'].default_value = 0.3
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.01

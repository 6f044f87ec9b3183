# matfarm: dialect=named blender=5.0
# family: ground
# name: Rippled Beach Sand
# tags: ground, sand, beach, dune, ripples, beige, fine, granular
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    ripples = nodes.new('ShaderNodeTexWave')
    grains = nodes.new('ShaderNodeTexWhiteNoise')
    grain_ramp = nodes.new('ShaderNodeValToRGB')
    tone = nodes.new('ShaderNodeTexNoise')
    sand_ramp = nodes.new('ShaderNodeValToRGB')
    grain_mix = nodes.new('ShaderNodeMix')
    crest_mix = nodes.new('ShaderNodeMix')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    ripples.wave_type = 'BANDS'
    ripples.bands_direction = 'Y'
    ripples.wave_profile = 'SAW'
    grain_mix.data_type = 'RGBA'
    grain_mix.blend_type = 'MULTIPLY'
    crest_mix.data_type = 'RGBA'
    crest_mix.blend_type = 'OVERLAY'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], ripples.inputs['Vector'])
    links.new(coords.outputs['Object'], grains.inputs['Vector'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(grains.outputs['Value'], grain_ramp.inputs['Fac'])
    links.new(tone.outputs['Fac'], sand_ramp.inputs['Fac'])
    links.new(sand_ramp.outputs['Color'], grain_mix.inputs['A'])
    links.new(grain_ramp.outputs['Color'], grain_mix.inputs['B'])
    links.new(ripples.outputs['Fac'], crest_mix.inputs['Factor'])
    links.new(grain_mix.outputs['Result'], crest_mix.inputs['A'])
    links.new(crest_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(grains.outputs['Value'], height.inputs['Value'])
    links.new(ripples.outputs['Fac'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    ripples.inputs['Scale'].default_value = 0.8
    ripples.inputs['Distortion'].default_value = 6.0
    ripples.inputs['Detail'].default_value = 3.0
    ripples.inputs['Detail Scale'].default_value = 0.6
    grain_ramp.color_ramp.elements[0].position = 0.0
    grain_ramp.color_ramp.elements[0].color = [0.55, 0.5, 0.45, 1.0]
    grain_ramp.color_ramp.elements[1].position = 1.0
    grain_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tone.inputs['Scale'].default_value = 2.0
    tone.inputs['Detail'].default_value = 6.0
    sand_ramp.color_ramp.elements[0].position = 0.35
    sand_ramp.color_ramp.elements[0].color = [0.36, 0.27, 0.16, 1.0]
    sand_ramp.color_ramp.elements[1].position = 0.7
    sand_ramp.color_ramp.elements[1].color = [0.5, 0.4, 0.26, 1.0]
    grain_mix.inputs['Factor'].default_value = 1.0
    crest_mix.inputs['B'].default_value = [0.62, 0.6, 0.55, 1.0]
    height.inputs['Value_001'].default_value = 0.08
    bsdf.inputs['Roughness'].default_value = 0.97
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.02

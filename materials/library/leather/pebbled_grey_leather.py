# matfarm: dialect=named blender=5.0
# family: leather
# name: Pebbled Grey Leather
# tags: leather, grey, pebbled, taurillon, large grain, matte, bag
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    jitter = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    grain = nodes.new('ShaderNodeTexVoronoi')
    channels = nodes.new('ShaderNodeMapRange')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    valley = nodes.new('ShaderNodeMath')
    valley_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'RGBA'
    warp_mix.blend_type = 'LINEAR_LIGHT'
    grain.feature = 'DISTANCE_TO_EDGE'
    valley.operation = 'SUBTRACT'
    valley_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], jitter.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(jitter.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], grain.inputs['Vector'])
    links.new(grain.outputs['Distance'], channels.inputs['Value'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(channels.outputs['Result'], valley.inputs['Value_001'])
    links.new(valley.outputs['Value'], valley_mix.inputs['Factor'])
    links.new(hide_ramp.outputs['Color'], valley_mix.inputs['A'])
    links.new(channels.outputs['Result'], rough.inputs['Value'])
    links.new(channels.outputs['Result'], bump.inputs['Height'])
    links.new(valley_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    jitter.inputs['Scale'].default_value = 30.0
    jitter.inputs['Detail'].default_value = 2.0
    jitter.inputs['Roughness'].default_value = 0.5
    warp_mix.inputs['Factor'].default_value = 0.012
    grain.inputs['Scale'].default_value = 45.0
    grain.inputs['Randomness'].default_value = 1.0
    channels.inputs['From Min'].default_value = 0.0
    channels.inputs['From Max'].default_value = 0.12
    channels.inputs['To Min'].default_value = 0.0
    channels.inputs['To Max'].default_value = 1.0
    tone.inputs['Scale'].default_value = 2.0
    tone.inputs['Detail'].default_value = 5.0
    tone.inputs['Roughness'].default_value = 0.5
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.091, 0.087, 0.078, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.7
    hide_ramp.color_ramp.elements[1].color = [0.144, 0.138, 0.127, 1.0]
    valley.inputs['Value'].default_value = 1.0
    valley_mix.inputs['B'].default_value = [0.042, 0.04, 0.037, 1.0]
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.75
    rough.inputs['To Max'].default_value = 0.55
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.004
    bsdf.inputs['Specular IOR Level'].default_value = 0.4

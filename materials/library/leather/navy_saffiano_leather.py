# matfarm: dialect=named blender=5.0
# family: leather
# name: Navy Saffiano Leather
# tags: leather, navy, blue, saffiano, embossed, crosshatch, wax, wallet
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    jitter = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    rot_a = nodes.new('ShaderNodeMapping')
    rot_b = nodes.new('ShaderNodeMapping')
    hatch_a = nodes.new('ShaderNodeTexWave')
    hatch_b = nodes.new('ShaderNodeTexWave')
    hatch = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    cavity_ramp = nodes.new('ShaderNodeValToRGB')
    cavity_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'RGBA'
    warp_mix.blend_type = 'LINEAR_LIGHT'
    hatch_a.wave_type = 'BANDS'
    hatch_a.wave_profile = 'SIN'
    hatch_a.bands_direction = 'X'
    hatch_b.wave_type = 'BANDS'
    hatch_b.wave_profile = 'SIN'
    hatch_b.bands_direction = 'X'
    hatch.operation = 'MULTIPLY'
    cavity_mix.data_type = 'RGBA'
    cavity_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], jitter.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(jitter.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], rot_a.inputs['Vector'])
    links.new(warp_mix.outputs['Result'], rot_b.inputs['Vector'])
    links.new(rot_a.outputs['Vector'], hatch_a.inputs['Vector'])
    links.new(rot_b.outputs['Vector'], hatch_b.inputs['Vector'])
    links.new(hatch_a.outputs['Fac'], hatch.inputs['Value'])
    links.new(hatch_b.outputs['Fac'], hatch.inputs['Value_001'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(hatch.outputs['Value'], cavity_ramp.inputs['Fac'])
    links.new(hide_ramp.outputs['Color'], cavity_mix.inputs['A'])
    links.new(cavity_ramp.outputs['Color'], cavity_mix.inputs['B'])
    links.new(hatch.outputs['Value'], rough.inputs['Value'])
    links.new(hatch.outputs['Value'], bump.inputs['Height'])
    links.new(cavity_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    jitter.inputs['Scale'].default_value = 40.0
    jitter.inputs['Detail'].default_value = 2.0
    jitter.inputs['Roughness'].default_value = 0.5
    warp_mix.inputs['Factor'].default_value = 0.004
    rot_a.inputs['Rotation'].default_value = [0.0, 0.0, 0.5]
    rot_b.inputs['Rotation'].default_value = [0.0, 0.0, -0.5]
    hatch_a.inputs['Scale'].default_value = 32.0
    hatch_a.inputs['Distortion'].default_value = 0.0
    hatch_a.inputs['Detail'].default_value = 0.0
    hatch_a.inputs['Detail Scale'].default_value = 1.0
    hatch_a.inputs['Detail Roughness'].default_value = 0.5
    hatch_b.inputs['Scale'].default_value = 32.0
    hatch_b.inputs['Distortion'].default_value = 0.0
    hatch_b.inputs['Detail'].default_value = 0.0
    hatch_b.inputs['Detail Scale'].default_value = 1.0
    hatch_b.inputs['Detail Roughness'].default_value = 0.5
    tone.inputs['Scale'].default_value = 3.0
    tone.inputs['Detail'].default_value = 4.0
    tone.inputs['Roughness'].default_value = 0.5
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.01, 0.015, 0.042, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.7
    hide_ramp.color_ramp.elements[1].color = [0.016, 0.025, 0.068, 1.0]
    cavity_ramp.color_ramp.elements[0].position = 0.0
    cavity_ramp.color_ramp.elements[0].color = [0.162, 0.162, 0.162, 1.0]
    cavity_ramp.color_ramp.elements[1].position = 0.5
    cavity_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    cavity_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.5
    rough.inputs['To Max'].default_value = 0.32
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.3
    bsdf.inputs['Coat Roughness'].default_value = 0.25

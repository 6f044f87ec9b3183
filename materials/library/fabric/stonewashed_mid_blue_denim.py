# matfarm: dialect=named blender=5.0
# family: fabric
# name: Stonewashed Mid-Blue Denim
# tags: fabric, denim, mid blue, blue, stonewashed, twill, jeans, cotton
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    twill_tilt = nodes.new('ShaderNodeMapping')
    twill = nodes.new('ShaderNodeTexWave')
    streak_stretch = nodes.new('ShaderNodeMapping')
    streaks = nodes.new('ShaderNodeTexNoise')
    fade = nodes.new('ShaderNodeTexNoise')
    wash = nodes.new('ShaderNodeMath')
    wash_ramp = nodes.new('ShaderNodeValToRGB')
    weft_show = nodes.new('ShaderNodeMapRange')
    weft_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    twill.wave_type = 'BANDS'
    twill.wave_profile = 'SAW'
    twill.bands_direction = 'X'
    wash.operation = 'MULTIPLY_ADD'
    weft_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], twill_tilt.inputs['Vector'])
    links.new(twill_tilt.outputs['Vector'], twill.inputs['Vector'])
    links.new(coords.outputs['Object'], streak_stretch.inputs['Vector'])
    links.new(streak_stretch.outputs['Vector'], streaks.inputs['Vector'])
    links.new(coords.outputs['Object'], fade.inputs['Vector'])
    links.new(streaks.outputs['Fac'], wash.inputs['Value'])
    links.new(fade.outputs['Fac'], wash.inputs['Value_002'])
    links.new(wash.outputs['Value'], wash_ramp.inputs['Fac'])
    links.new(twill.outputs['Fac'], weft_show.inputs['Value'])
    links.new(weft_show.outputs['Result'], weft_mix.inputs['Factor'])
    links.new(wash_ramp.outputs['Color'], weft_mix.inputs['A'])
    links.new(twill.outputs['Fac'], bump.inputs['Height'])
    links.new(weft_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    twill_tilt.inputs['Rotation'].default_value = [0.0, 0.0, 0.35]
    twill.inputs['Scale'].default_value = 50.0
    twill.inputs['Distortion'].default_value = 0.0
    twill.inputs['Detail'].default_value = 0.0
    twill.inputs['Detail Scale'].default_value = 1.0
    twill.inputs['Detail Roughness'].default_value = 0.5
    streak_stretch.inputs['Scale'].default_value = [60.0, 3.0, 1.0]
    streaks.inputs['Scale'].default_value = 2.0
    streaks.inputs['Detail'].default_value = 4.0
    streaks.inputs['Roughness'].default_value = 0.5
    fade.inputs['Scale'].default_value = 1.8
    fade.inputs['Detail'].default_value = 5.0
    fade.inputs['Roughness'].default_value = 0.5
    wash.inputs['Value_001'].default_value = 0.6
    wash_ramp.color_ramp.elements[0].position = 0.5
    wash_ramp.color_ramp.elements[0].color = [0.013, 0.036, 0.098, 1.0]
    wash_ramp.color_ramp.elements[1].position = 1.0
    wash_ramp.color_ramp.elements[1].color = [0.068, 0.138, 0.279, 1.0]
    weft_show.inputs['From Min'].default_value = 0.6
    weft_show.inputs['From Max'].default_value = 0.9
    weft_show.inputs['To Min'].default_value = 0.0
    weft_show.inputs['To Max'].default_value = 0.3
    weft_mix.inputs['B'].default_value = [0.539, 0.591, 0.672, 1.0]
    bump.inputs['Strength'].default_value = 0.35
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bsdf.inputs['Sheen Weight'].default_value = 0.1

# matfarm: dialect=named blender=5.0
# family: fabric
# name: Red Buffalo Check Flannel
# tags: fabric, plaid, buffalo check, flannel, red, black, check, lumberjack
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp = nodes.new('ShaderNodeTexWave')
    weft = nodes.new('ShaderNodeTexWave')
    warp_sett = nodes.new('ShaderNodeValToRGB')
    weft_sett = nodes.new('ShaderNodeValToRGB')
    twill = nodes.new('ShaderNodeTexWave')
    cross_fac = nodes.new('ShaderNodeMapRange')
    cross = nodes.new('ShaderNodeMix')
    fuzz = nodes.new('ShaderNodeTexNoise')
    fuzz_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    warp.wave_type = 'BANDS'
    warp.wave_profile = 'SAW'
    warp.bands_direction = 'X'
    weft.wave_type = 'BANDS'
    weft.wave_profile = 'SAW'
    weft.bands_direction = 'Y'
    warp_sett.color_ramp.interpolation = 'CONSTANT'
    weft_sett.color_ramp.interpolation = 'CONSTANT'
    twill.wave_type = 'BANDS'
    twill.wave_profile = 'SIN'
    twill.bands_direction = 'DIAGONAL'
    cross.data_type = 'RGBA'
    fuzz_mix.data_type = 'RGBA'
    fuzz_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], warp.inputs['Vector'])
    links.new(coords.outputs['Object'], weft.inputs['Vector'])
    links.new(warp.outputs['Fac'], warp_sett.inputs['Fac'])
    links.new(weft.outputs['Fac'], weft_sett.inputs['Fac'])
    links.new(coords.outputs['Object'], twill.inputs['Vector'])
    links.new(twill.outputs['Fac'], cross_fac.inputs['Value'])
    links.new(cross_fac.outputs['Result'], cross.inputs['Factor'])
    links.new(warp_sett.outputs['Color'], cross.inputs['A'])
    links.new(weft_sett.outputs['Color'], cross.inputs['B'])
    links.new(coords.outputs['Object'], fuzz.inputs['Vector'])
    links.new(cross.outputs['Result'], fuzz_mix.inputs['A'])
    links.new(fuzz.outputs['Color'], fuzz_mix.inputs['B'])
    links.new(fuzz.outputs['Fac'], bump.inputs['Height'])
    links.new(fuzz_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp.inputs['Scale'].default_value = 2.6
    warp.inputs['Distortion'].default_value = 0.0
    warp.inputs['Detail'].default_value = 0.0
    warp.inputs['Detail Scale'].default_value = 1.0
    warp.inputs['Detail Roughness'].default_value = 0.5
    weft.inputs['Scale'].default_value = 2.6
    weft.inputs['Distortion'].default_value = 0.0
    weft.inputs['Detail'].default_value = 0.0
    weft.inputs['Detail Scale'].default_value = 1.0
    weft.inputs['Detail Roughness'].default_value = 0.5
    warp_sett.color_ramp.elements[0].position = 0.0
    warp_sett.color_ramp.elements[0].color = [0.366, 0.009, 0.012, 1.0]
    warp_sett.color_ramp.elements[1].position = 0.5
    warp_sett.color_ramp.elements[1].color = [0.007, 0.005, 0.006, 1.0]
    weft_sett.color_ramp.elements[0].position = 0.0
    weft_sett.color_ramp.elements[0].color = [0.366, 0.009, 0.012, 1.0]
    weft_sett.color_ramp.elements[1].position = 0.5
    weft_sett.color_ramp.elements[1].color = [0.007, 0.005, 0.006, 1.0]
    twill.inputs['Scale'].default_value = 40.0
    twill.inputs['Distortion'].default_value = 0.0
    twill.inputs['Detail'].default_value = 0.0
    twill.inputs['Detail Scale'].default_value = 1.0
    twill.inputs['Detail Roughness'].default_value = 0.5
    cross_fac.inputs['From Min'].default_value = 0.0
    cross_fac.inputs['From Max'].default_value = 1.0
    cross_fac.inputs['To Min'].default_value = 0.35
    cross_fac.inputs['To Max'].default_value = 0.65
    fuzz.inputs['Scale'].default_value = 150.0
    fuzz.inputs['Detail'].default_value = 6.0
    fuzz.inputs['Roughness'].default_value = 0.5
    fuzz_mix.inputs['Factor'].default_value = 0.15
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.2
    bsdf.inputs['Sheen Weight'].default_value = 0.8
    bsdf.inputs['Sheen Roughness'].default_value = 0.5

# matfarm: dialect=named blender=5.0
# family: fabric
# name: Wool Tartan
# tags: fabric, tartan, plaid, wool, woven, red, green, check, twill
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
    twill_ramp = nodes.new('ShaderNodeMapRange')
    cross = nodes.new('ShaderNodeMix')
    fuzz = nodes.new('ShaderNodeTexNoise')
    fuzz_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    cross.data_type = 'RGBA'
    fuzz_mix.data_type = 'RGBA'
    fuzz_mix.blend_type = 'OVERLAY'
    warp.wave_type = 'BANDS'
    warp.bands_direction = 'X'
    warp.wave_profile = 'SAW'
    weft.wave_type = 'BANDS'
    weft.bands_direction = 'Y'
    weft.wave_profile = 'SAW'
    twill.wave_type = 'BANDS'
    twill.bands_direction = 'DIAGONAL'
    twill.wave_profile = 'SIN'
    warp_sett.color_ramp.interpolation = 'CONSTANT'
    weft_sett.color_ramp.interpolation = 'CONSTANT'

    links.new(coords.outputs['Object'], warp.inputs['Vector'])
    links.new(coords.outputs['Object'], weft.inputs['Vector'])
    links.new(coords.outputs['Object'], twill.inputs['Vector'])
    links.new(coords.outputs['Object'], fuzz.inputs['Vector'])
    links.new(warp.outputs['Fac'], warp_sett.inputs['Fac'])
    links.new(weft.outputs['Fac'], weft_sett.inputs['Fac'])
    links.new(twill.outputs['Fac'], twill_ramp.inputs['Value'])
    links.new(twill_ramp.outputs['Result'], cross.inputs['Factor'])
    links.new(warp_sett.outputs['Color'], cross.inputs['A'])
    links.new(weft_sett.outputs['Color'], cross.inputs['B'])
    links.new(cross.outputs['Result'], fuzz_mix.inputs['A'])
    links.new(fuzz.outputs['Color'], fuzz_mix.inputs['B'])
    links.new(fuzz_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(twill.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp.inputs['Scale'].default_value = 0.25
    weft.inputs['Scale'].default_value = 0.25
    warp_sett.color_ramp.elements[0].position = 0.0
    warp_sett.color_ramp.elements[0].color = [0.28, 0.015, 0.02, 1.0]
    warp_sett.color_ramp.elements[1].position = 0.9
    warp_sett.color_ramp.elements[1].color = [0.5, 0.4, 0.05, 1.0]
    stop = warp_sett.color_ramp.elements.new(0.35)
    stop.color = [0.01, 0.05, 0.025, 1.0]
    stop = warp_sett.color_ramp.elements.new(0.6)
    stop.color = [0.01, 0.015, 0.06, 1.0]
    stop = warp_sett.color_ramp.elements.new(0.7)
    stop.color = [0.28, 0.015, 0.02, 1.0]
    weft_sett.color_ramp.elements[0].position = 0.0
    weft_sett.color_ramp.elements[0].color = [0.28, 0.015, 0.02, 1.0]
    weft_sett.color_ramp.elements[1].position = 0.9
    weft_sett.color_ramp.elements[1].color = [0.5, 0.4, 0.05, 1.0]
    stop = weft_sett.color_ramp.elements.new(0.35)
    stop.color = [0.01, 0.05, 0.025, 1.0]
    stop = weft_sett.color_ramp.elements.new(0.6)
    stop.color = [0.01, 0.015, 0.06, 1.0]
    stop = weft_sett.color_ramp.elements.new(0.7)
    stop.color = [0.28, 0.015, 0.02, 1.0]
    twill.inputs['Scale'].default_value = 12.0
    twill_ramp.inputs['From Min'].default_value = 0.45
    twill_ramp.inputs['From Max'].default_value = 0.55
    fuzz.inputs['Scale'].default_value = 60.0
    fuzz.inputs['Detail'].default_value = 6.0
    fuzz_mix.inputs['Factor'].default_value = 0.25
    bsdf.inputs['Roughness'].default_value = 0.92
    bsdf.inputs['Sheen Weight'].default_value = 0.5
    bsdf.inputs['Specular IOR Level'].default_value = 0.25
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.002

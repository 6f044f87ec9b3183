# matfarm: dialect=named blender=5.0
# family: fabric
# name: Woven Jute Basketweave
# tags: fabric, woven, jute, basketweave, rug, natural fibre, tan, coarse
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    cells = nodes.new('ShaderNodeTexChecker')
    warp = nodes.new('ShaderNodeTexWave')
    weft = nodes.new('ShaderNodeTexWave')
    over = nodes.new('ShaderNodeMix')
    fibre = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    strand_ramp = nodes.new('ShaderNodeValToRGB')
    tone = nodes.new('ShaderNodeTexNoise')
    tone_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    over.data_type = 'FLOAT'
    height.operation = 'MULTIPLY_ADD'
    tone_mix.data_type = 'RGBA'
    tone_mix.blend_type = 'MULTIPLY'
    warp.wave_type = 'BANDS'
    warp.bands_direction = 'X'
    warp.wave_profile = 'SIN'
    weft.wave_type = 'BANDS'
    weft.bands_direction = 'Y'
    weft.wave_profile = 'SIN'

    links.new(coords.outputs['Object'], cells.inputs['Vector'])
    links.new(coords.outputs['Object'], warp.inputs['Vector'])
    links.new(coords.outputs['Object'], weft.inputs['Vector'])
    links.new(coords.outputs['Object'], fibre.inputs['Vector'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(cells.outputs['Fac'], over.inputs['Factor'])
    links.new(warp.outputs['Fac'], over.inputs['A'])
    links.new(weft.outputs['Fac'], over.inputs['B'])
    links.new(fibre.outputs['Fac'], height.inputs['Value'])
    links.new(over.outputs['Result'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], strand_ramp.inputs['Fac'])
    links.new(strand_ramp.outputs['Color'], tone_mix.inputs['A'])
    links.new(tone.outputs['Color'], tone_mix.inputs['B'])
    links.new(tone_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    cells.inputs['Scale'].default_value = 20.0
    warp.inputs['Scale'].default_value = 18.85
    warp.inputs['Distortion'].default_value = 0.2
    warp.inputs['Detail'].default_value = 2.0
    weft.inputs['Scale'].default_value = 18.85
    weft.inputs['Distortion'].default_value = 0.2
    weft.inputs['Detail'].default_value = 2.0
    fibre.inputs['Scale'].default_value = 120.0
    fibre.inputs['Detail'].default_value = 6.0
    height.inputs['Value_001'].default_value = 0.3
    strand_ramp.color_ramp.elements[0].position = 0.1
    strand_ramp.color_ramp.elements[0].color = [0.05, 0.03, 0.012, 1.0]
    strand_ramp.color_ramp.elements[1].position = 1.0
    strand_ramp.color_ramp.elements[1].color = [0.5, 0.36, 0.18, 1.0]
    tone.inputs['Scale'].default_value = 3.0
    tone.inputs['Detail'].default_value = 4.0
    tone_mix.inputs['Factor'].default_value = 0.25
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Sheen Weight'].default_value = 0.3
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.008

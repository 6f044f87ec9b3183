# matfarm: dialect=named blender=5.0
# family: fabric
# name: Breton Stripe Jersey
# tags: fabric, stripes, breton, navy, white, knit, jersey, marine
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stripes = nodes.new('ShaderNodeTexWave')
    band = nodes.new('ShaderNodeMath')
    stripe_mix = nodes.new('ShaderNodeMix')
    wales = nodes.new('ShaderNodeTexWave')
    loops = nodes.new('ShaderNodeTexWave')
    knit = nodes.new('ShaderNodeMath')
    gap = nodes.new('ShaderNodeMath')
    knit_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    stripes.wave_type = 'BANDS'
    stripes.wave_profile = 'SAW'
    stripes.bands_direction = 'Y'
    band.operation = 'GREATER_THAN'
    stripe_mix.data_type = 'RGBA'
    wales.wave_type = 'BANDS'
    wales.wave_profile = 'SIN'
    wales.bands_direction = 'X'
    loops.wave_type = 'BANDS'
    loops.wave_profile = 'SIN'
    loops.bands_direction = 'Y'
    knit.operation = 'MULTIPLY'
    gap.operation = 'SUBTRACT'
    knit_mix.data_type = 'RGBA'
    knit_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], stripes.inputs['Vector'])
    links.new(stripes.outputs['Fac'], band.inputs['Value'])
    links.new(band.outputs['Value'], stripe_mix.inputs['Factor'])
    links.new(coords.outputs['Object'], wales.inputs['Vector'])
    links.new(coords.outputs['Object'], loops.inputs['Vector'])
    links.new(wales.outputs['Fac'], knit.inputs['Value'])
    links.new(loops.outputs['Fac'], knit.inputs['Value_001'])
    links.new(knit.outputs['Value'], gap.inputs['Value_001'])
    links.new(gap.outputs['Value'], knit_mix.inputs['Factor'])
    links.new(stripe_mix.outputs['Result'], knit_mix.inputs['A'])
    links.new(knit.outputs['Value'], bump.inputs['Height'])
    links.new(knit_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stripes.inputs['Scale'].default_value = 4.5
    stripes.inputs['Distortion'].default_value = 0.0
    stripes.inputs['Detail'].default_value = 0.0
    stripes.inputs['Detail Scale'].default_value = 1.0
    stripes.inputs['Detail Roughness'].default_value = 0.5
    band.inputs['Value_001'].default_value = 0.62
    stripe_mix.inputs['A'].default_value = [0.847, 0.831, 0.776, 1.0]
    stripe_mix.inputs['B'].default_value = [0.013, 0.022, 0.068, 1.0]
    wales.inputs['Scale'].default_value = 120.0
    wales.inputs['Distortion'].default_value = 0.0
    wales.inputs['Detail'].default_value = 0.0
    wales.inputs['Detail Scale'].default_value = 1.0
    wales.inputs['Detail Roughness'].default_value = 0.5
    loops.inputs['Scale'].default_value = 150.0
    loops.inputs['Distortion'].default_value = 0.0
    loops.inputs['Detail'].default_value = 0.0
    loops.inputs['Detail Scale'].default_value = 1.0
    loops.inputs['Detail Roughness'].default_value = 0.5
    gap.inputs['Value'].default_value = 1.0
    knit_mix.inputs['B'].default_value = [0.352, 0.352, 0.352, 1.0]
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bsdf.inputs['Sheen Weight'].default_value = 0.4

# matfarm: dialect=named blender=5.0
# family: wood
# name: White Oak Veneer
# tags: wood, oak, white oak, veneer, light, natural, ray fleck, matte
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grain_stretch = nodes.new('ShaderNodeMapping')
    figure = nodes.new('ShaderNodeTexWave')
    fleck_map = nodes.new('ShaderNodeMapping')
    flecks = nodes.new('ShaderNodeTexVoronoi')
    fleck = nodes.new('ShaderNodeMapRange')
    pores = nodes.new('ShaderNodeTexNoise')
    grain = nodes.new('ShaderNodeMath')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    fleck_amount = nodes.new('ShaderNodeMath')
    fleck_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SAW'
    figure.bands_direction = 'Y'
    grain.operation = 'MULTIPLY_ADD'
    fleck_amount.operation = 'MULTIPLY'
    fleck_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], grain_stretch.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(coords.outputs['Object'], fleck_map.inputs['Vector'])
    links.new(fleck_map.outputs['Vector'], flecks.inputs['Vector'])
    links.new(flecks.outputs['Distance'], fleck.inputs['Value'])
    links.new(grain_stretch.outputs['Vector'], pores.inputs['Vector'])
    links.new(pores.outputs['Fac'], grain.inputs['Value'])
    links.new(figure.outputs['Fac'], grain.inputs['Value_002'])
    links.new(grain.outputs['Value'], wood_ramp.inputs['Fac'])
    links.new(fleck.outputs['Result'], fleck_amount.inputs['Value'])
    links.new(fleck_amount.outputs['Value'], fleck_mix.inputs['Factor'])
    links.new(wood_ramp.outputs['Color'], fleck_mix.inputs['A'])
    links.new(grain.outputs['Value'], bump.inputs['Height'])
    links.new(fleck_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grain_stretch.inputs['Scale'].default_value = [0.15, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 14.0
    figure.inputs['Distortion'].default_value = 5.0
    figure.inputs['Detail'].default_value = 4.0
    figure.inputs['Detail Scale'].default_value = 1.5
    figure.inputs['Detail Roughness'].default_value = 0.6
    fleck_map.inputs['Scale'].default_value = [0.5, 6.0, 1.0]
    flecks.inputs['Scale'].default_value = 12.0
    flecks.inputs['Randomness'].default_value = 1.0
    fleck.inputs['From Min'].default_value = 0.0
    fleck.inputs['From Max'].default_value = 0.25
    fleck.inputs['To Min'].default_value = 1.0
    fleck.inputs['To Max'].default_value = 0.0
    pores.inputs['Scale'].default_value = 120.0
    pores.inputs['Detail'].default_value = 2.0
    pores.inputs['Roughness'].default_value = 0.5
    grain.inputs['Value_001'].default_value = 0.35
    wood_ramp.color_ramp.elements[0].position = 0.35
    wood_ramp.color_ramp.elements[0].color = [0.434, 0.254, 0.107, 1.0]
    wood_ramp.color_ramp.elements[1].position = 1.0
    wood_ramp.color_ramp.elements[1].color = [0.254, 0.144, 0.058, 1.0]
    fleck_amount.inputs['Value_001'].default_value = 0.6
    fleck_mix.inputs['B'].default_value = [0.716, 0.546, 0.332, 1.0]
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.55
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

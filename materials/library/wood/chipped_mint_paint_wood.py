# matfarm: dialect=named blender=5.0
# family: wood
# name: Chipped Mint Paint on Wood
# tags: wood, painted, chipped, peeling, mint, green, weathered, shabby
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grain_stretch = nodes.new('ShaderNodeMapping')
    figure = nodes.new('ShaderNodeTexWave')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    flakes = nodes.new('ShaderNodeTexNoise')
    chip_in = nodes.new('ShaderNodeMath')
    chip = nodes.new('ShaderNodeMapRange')
    edge = nodes.new('ShaderNodeMapRange')
    paint_ramp = nodes.new('ShaderNodeValToRGB')
    rim_mix = nodes.new('ShaderNodeMix')
    chip_mix = nodes.new('ShaderNodeMix')
    paint_layer = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SAW'
    figure.bands_direction = 'Y'
    chip_in.operation = 'MULTIPLY_ADD'
    rim_mix.data_type = 'RGBA'
    chip_mix.data_type = 'RGBA'
    paint_layer.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], grain_stretch.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(figure.outputs['Fac'], wood_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], flakes.inputs['Vector'])
    links.new(figure.outputs['Fac'], chip_in.inputs['Value'])
    links.new(flakes.outputs['Fac'], chip_in.inputs['Value_002'])
    links.new(chip_in.outputs['Value'], chip.inputs['Value'])
    links.new(chip_in.outputs['Value'], edge.inputs['Value'])
    links.new(flakes.outputs['Fac'], paint_ramp.inputs['Fac'])
    links.new(edge.outputs['Result'], rim_mix.inputs['Factor'])
    links.new(paint_ramp.outputs['Color'], rim_mix.inputs['A'])
    links.new(chip.outputs['Result'], chip_mix.inputs['Factor'])
    links.new(rim_mix.outputs['Result'], chip_mix.inputs['A'])
    links.new(wood_ramp.outputs['Color'], chip_mix.inputs['B'])
    links.new(chip.outputs['Result'], paint_layer.inputs['Value_001'])
    links.new(chip.outputs['Result'], rough.inputs['Value'])
    links.new(figure.outputs['Fac'], relief.inputs['Value'])
    links.new(paint_layer.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(chip_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grain_stretch.inputs['Scale'].default_value = [0.12, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 8.0
    figure.inputs['Distortion'].default_value = 10.0
    figure.inputs['Detail'].default_value = 4.0
    figure.inputs['Detail Scale'].default_value = 1.0
    figure.inputs['Detail Roughness'].default_value = 0.5
    wood_ramp.color_ramp.elements[0].position = 0.2
    wood_ramp.color_ramp.elements[0].color = [0.156, 0.133, 0.107, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.9
    wood_ramp.color_ramp.elements[1].color = [0.332, 0.296, 0.254, 1.0]
    flakes.inputs['Scale'].default_value = 7.0
    flakes.inputs['Detail'].default_value = 8.0
    flakes.inputs['Roughness'].default_value = 0.7
    chip_in.inputs['Value_001'].default_value = 0.15
    chip.inputs['From Min'].default_value = 0.6
    chip.inputs['From Max'].default_value = 0.62
    chip.inputs['To Min'].default_value = 0.0
    chip.inputs['To Max'].default_value = 1.0
    edge.inputs['From Min'].default_value = 0.56
    edge.inputs['From Max'].default_value = 0.6
    edge.inputs['To Min'].default_value = 0.0
    edge.inputs['To Max'].default_value = 1.0
    paint_ramp.color_ramp.elements[0].position = 0.3
    paint_ramp.color_ramp.elements[0].color = [0.262, 0.539, 0.434, 1.0]
    paint_ramp.color_ramp.elements[1].position = 0.7
    paint_ramp.color_ramp.elements[1].color = [0.361, 0.644, 0.527, 1.0]
    rim_mix.inputs['B'].default_value = [0.687, 0.791, 0.716, 1.0]
    paint_layer.inputs['Value'].default_value = 1.0
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.5
    rough.inputs['To Max'].default_value = 0.85
    relief.inputs['Value_001'].default_value = 0.05
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Specular IOR Level'].default_value = 0.4

# matfarm: dialect=named blender=5.0
# family: wood
# name: Espresso Lacquered Wood
# tags: wood, dark, stained, espresso, lacquered, glossy, furniture, brown
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grain_stretch = nodes.new('ShaderNodeMapping')
    figure = nodes.new('ShaderNodeTexWave')
    pores = nodes.new('ShaderNodeTexNoise')
    grain = nodes.new('ShaderNodeMath')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SIN'
    figure.bands_direction = 'Y'
    grain.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], grain_stretch.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], pores.inputs['Vector'])
    links.new(pores.outputs['Fac'], grain.inputs['Value'])
    links.new(figure.outputs['Fac'], grain.inputs['Value_002'])
    links.new(grain.outputs['Value'], wood_ramp.inputs['Fac'])
    links.new(grain.outputs['Value'], bump.inputs['Height'])
    links.new(wood_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grain_stretch.inputs['Scale'].default_value = [0.1, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 10.0
    figure.inputs['Distortion'].default_value = 7.0
    figure.inputs['Detail'].default_value = 3.0
    figure.inputs['Detail Scale'].default_value = 1.0
    figure.inputs['Detail Roughness'].default_value = 0.5
    pores.inputs['Scale'].default_value = 90.0
    pores.inputs['Detail'].default_value = 2.0
    pores.inputs['Roughness'].default_value = 0.5
    grain.inputs['Value_001'].default_value = 0.3
    wood_ramp.color_ramp.elements[0].position = 0.3
    wood_ramp.color_ramp.elements[0].color = [0.007, 0.003, 0.002, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.9
    wood_ramp.color_ramp.elements[1].color = [0.042, 0.016, 0.008, 1.0]
    bump.inputs['Strength'].default_value = 0.05
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.25
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 1.0
    bsdf.inputs['Coat Roughness'].default_value = 0.04

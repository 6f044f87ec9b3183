# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Cobalt Drip Glaze
# tags: ceramic, glazed, cobalt, blue, reactive glaze, drips, glossy, pottery
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stretch = nodes.new('ShaderNodeMapping')
    drips = nodes.new('ShaderNodeTexNoise')
    glaze_ramp = nodes.new('ShaderNodeValToRGB')
    bloom = nodes.new('ShaderNodeTexNoise')
    bloom_ramp = nodes.new('ShaderNodeValToRGB')
    bloom_mix = nodes.new('ShaderNodeMix')
    pin = nodes.new('ShaderNodeTexVoronoi')
    pin_ramp = nodes.new('ShaderNodeValToRGB')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    bloom_mix.data_type = 'RGBA'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], drips.inputs['Vector'])
    links.new(drips.outputs['Fac'], glaze_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], bloom.inputs['Vector'])
    links.new(bloom.outputs['Fac'], bloom_ramp.inputs['Fac'])
    links.new(bloom_ramp.outputs['Alpha'], bloom_mix.inputs['Factor'])
    links.new(glaze_ramp.outputs['Color'], bloom_mix.inputs['A'])
    links.new(bloom_ramp.outputs['Color'], bloom_mix.inputs['B'])
    links.new(bloom_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(coords.outputs['Object'], pin.inputs['Vector'])
    links.new(pin.outputs['Distance'], pin_ramp.inputs['Fac'])
    links.new(drips.outputs['Fac'], height.inputs['Value'])
    links.new(pin_ramp.outputs['Color'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stretch.inputs['Scale'].default_value = [4.0, 0.4, 1.0]
    drips.inputs['Scale'].default_value = 3.0
    drips.inputs['Detail'].default_value = 8.0
    drips.inputs['Roughness'].default_value = 0.6
    drips.inputs['Distortion'].default_value = 0.5
    glaze_ramp.color_ramp.elements[0].position = 0.3
    glaze_ramp.color_ramp.elements[0].color = [0.005, 0.015, 0.09, 1.0]
    glaze_ramp.color_ramp.elements[1].position = 0.75
    glaze_ramp.color_ramp.elements[1].color = [0.05, 0.16, 0.45, 1.0]
    stop = glaze_ramp.color_ramp.elements.new(0.55)
    stop.color = [0.01, 0.05, 0.22, 1.0]
    bloom.inputs['Scale'].default_value = 9.0
    bloom.inputs['Detail'].default_value = 6.0
    bloom_ramp.color_ramp.elements[0].position = 0.58
    bloom_ramp.color_ramp.elements[0].color = [0.3, 0.42, 0.5, 1.0]
    bloom_ramp.color_ramp.elements[0].alpha = 0.0
    bloom_ramp.color_ramp.elements[1].position = 0.72
    bloom_ramp.color_ramp.elements[1].color = [0.45, 0.55, 0.6, 1.0]
    bloom_ramp.color_ramp.elements[1].alpha = 0.45
    pin.inputs['Scale'].default_value = 60.0
    pin_ramp.color_ramp.elements[0].position = 0.0
    pin_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    pin_ramp.color_ramp.elements[1].position = 0.06
    pin_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    height.inputs['Value_001'].default_value = 0.5
    bsdf.inputs['Roughness'].default_value = 0.08
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.5
    bsdf.inputs['Coat Roughness'].default_value = 0.03
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.003

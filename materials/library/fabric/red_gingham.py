# matfarm: dialect=named blender=5.0
# family: fabric
# name: Red Gingham
# tags: fabric, gingham, check, red, white, cotton, tablecloth, picnic
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stripe_x = nodes.new('ShaderNodeTexWave')
    stripe_y = nodes.new('ShaderNodeTexWave')
    band_x = nodes.new('ShaderNodeMath')
    band_y = nodes.new('ShaderNodeMath')
    both = nodes.new('ShaderNodeMath')
    level = nodes.new('ShaderNodeMath')
    check_ramp = nodes.new('ShaderNodeValToRGB')
    weave = nodes.new('ShaderNodeTexWave')
    bump = nodes.new('ShaderNodeBump')

    stripe_x.wave_type = 'BANDS'
    stripe_x.wave_profile = 'SAW'
    stripe_x.bands_direction = 'X'
    stripe_y.wave_type = 'BANDS'
    stripe_y.wave_profile = 'SAW'
    stripe_y.bands_direction = 'Y'
    band_x.operation = 'GREATER_THAN'
    band_y.operation = 'GREATER_THAN'
    both.operation = 'ADD'
    level.operation = 'MULTIPLY'
    check_ramp.color_ramp.interpolation = 'CONSTANT'
    weave.wave_type = 'BANDS'
    weave.wave_profile = 'SIN'
    weave.bands_direction = 'DIAGONAL'

    links.new(coords.outputs['Object'], stripe_x.inputs['Vector'])
    links.new(coords.outputs['Object'], stripe_y.inputs['Vector'])
    links.new(stripe_x.outputs['Fac'], band_x.inputs['Value'])
    links.new(stripe_y.outputs['Fac'], band_y.inputs['Value'])
    links.new(band_x.outputs['Value'], both.inputs['Value'])
    links.new(band_y.outputs['Value'], both.inputs['Value_001'])
    links.new(both.outputs['Value'], level.inputs['Value'])
    links.new(level.outputs['Value'], check_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], weave.inputs['Vector'])
    links.new(weave.outputs['Fac'], bump.inputs['Height'])
    links.new(check_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stripe_x.inputs['Scale'].default_value = 4.2
    stripe_x.inputs['Distortion'].default_value = 0.0
    stripe_x.inputs['Detail'].default_value = 0.0
    stripe_x.inputs['Detail Scale'].default_value = 1.0
    stripe_x.inputs['Detail Roughness'].default_value = 0.5
    stripe_y.inputs['Scale'].default_value = 4.2
    stripe_y.inputs['Distortion'].default_value = 0.0
    stripe_y.inputs['Detail'].default_value = 0.0
    stripe_y.inputs['Detail Scale'].default_value = 1.0
    stripe_y.inputs['Detail Roughness'].default_value = 0.5
    band_x.inputs['Value_001'].default_value = 0.5
    band_y.inputs['Value_001'].default_value = 0.5
    level.inputs['Value_001'].default_value = 0.5
    check_ramp.color_ramp.elements[0].position = 0.0
    check_ramp.color_ramp.elements[0].color = [0.847, 0.815, 0.761, 1.0]
    check_ramp.color_ramp.elements[1].position = 0.4
    check_ramp.color_ramp.elements[1].color = [0.694, 0.231, 0.254, 1.0]
    stop = check_ramp.color_ramp.elements.new(0.8)
    stop.color = [0.445, 0.014, 0.024, 1.0]
    weave.inputs['Scale'].default_value = 60.0
    weave.inputs['Distortion'].default_value = 0.0
    weave.inputs['Detail'].default_value = 0.0
    weave.inputs['Detail Scale'].default_value = 1.0
    weave.inputs['Detail Roughness'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bsdf.inputs['Sheen Weight'].default_value = 0.2

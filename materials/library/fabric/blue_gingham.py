# matfarm: dialect=named blender=5.0
# family: fabric
# name: Blue Gingham
# tags: fabric, gingham, check, blue, white, cotton, shirt, small check
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    check_grid = nodes.new('ShaderNodeMapping')
    split = nodes.new('ShaderNodeSeparateXYZ')
    frac_x = nodes.new('ShaderNodeMath')
    frac_y = nodes.new('ShaderNodeMath')
    band_x = nodes.new('ShaderNodeMath')
    band_y = nodes.new('ShaderNodeMath')
    both = nodes.new('ShaderNodeMath')
    level = nodes.new('ShaderNodeMath')
    check_ramp = nodes.new('ShaderNodeValToRGB')
    grain = nodes.new('ShaderNodeTexNoise')
    fuzz_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    frac_x.operation = 'FRACT'
    frac_y.operation = 'FRACT'
    band_x.operation = 'LESS_THAN'
    band_y.operation = 'LESS_THAN'
    both.operation = 'ADD'
    level.operation = 'MULTIPLY'
    check_ramp.color_ramp.interpolation = 'CONSTANT'
    fuzz_mix.data_type = 'RGBA'
    fuzz_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], check_grid.inputs['Vector'])
    links.new(check_grid.outputs['Vector'], split.inputs['Vector'])
    links.new(split.outputs['X'], frac_x.inputs['Value'])
    links.new(split.outputs['Y'], frac_y.inputs['Value'])
    links.new(frac_x.outputs['Value'], band_x.inputs['Value'])
    links.new(frac_y.outputs['Value'], band_y.inputs['Value'])
    links.new(band_x.outputs['Value'], both.inputs['Value'])
    links.new(band_y.outputs['Value'], both.inputs['Value_001'])
    links.new(both.outputs['Value'], level.inputs['Value'])
    links.new(level.outputs['Value'], check_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(check_ramp.outputs['Color'], fuzz_mix.inputs['A'])
    links.new(grain.outputs['Color'], fuzz_mix.inputs['B'])
    links.new(grain.outputs['Fac'], bump.inputs['Height'])
    links.new(fuzz_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    check_grid.inputs['Scale'].default_value = [12.0, 12.0, 1.0]
    band_x.inputs['Value_001'].default_value = 0.5
    band_y.inputs['Value_001'].default_value = 0.5
    level.inputs['Value_001'].default_value = 0.5
    check_ramp.color_ramp.elements[0].position = 0.0
    check_ramp.color_ramp.elements[0].color = [0.855, 0.847, 0.807, 1.0]
    check_ramp.color_ramp.elements[1].position = 0.4
    check_ramp.color_ramp.elements[1].color = [0.309, 0.397, 0.597, 1.0]
    stop = check_ramp.color_ramp.elements.new(0.9)
    stop.color = [0.024, 0.072, 0.262, 1.0]
    grain.inputs['Scale'].default_value = 200.0
    grain.inputs['Detail'].default_value = 2.0
    grain.inputs['Roughness'].default_value = 0.5
    fuzz_mix.inputs['Factor'].default_value = 0.08
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.3

# matfarm: dialect=named blender=5.0
# family: fabric
# name: Black and White Houndstooth
# tags: fabric, houndstooth, dogtooth, black, white, wool, check, suiting
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    tooth_grid = nodes.new('ShaderNodeMapping')
    split = nodes.new('ShaderNodeSeparateXYZ')
    frac_x = nodes.new('ShaderNodeMath')
    frac_y = nodes.new('ShaderNodeMath')
    left = nodes.new('ShaderNodeMath')
    low = nodes.new('ShaderNodeMath')
    solid = nodes.new('ShaderNodeMath')
    differ = nodes.new('ShaderNodeMath')
    odd = nodes.new('ShaderNodeMath')
    diag_sum = nodes.new('ShaderNodeMath')
    diag_freq = nodes.new('ShaderNodeMath')
    diag = nodes.new('ShaderNodeMath')
    stripe = nodes.new('ShaderNodeMath')
    points = nodes.new('ShaderNodeMath')
    teeth = nodes.new('ShaderNodeMath')
    tooth_mix = nodes.new('ShaderNodeMix')
    fuzz = nodes.new('ShaderNodeTexNoise')
    fuzz_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    frac_x.operation = 'FRACT'
    frac_y.operation = 'FRACT'
    left.operation = 'LESS_THAN'
    low.operation = 'LESS_THAN'
    solid.operation = 'MULTIPLY'
    differ.operation = 'SUBTRACT'
    odd.operation = 'ABSOLUTE'
    diag_sum.operation = 'ADD'
    diag_freq.operation = 'MULTIPLY'
    diag.operation = 'FRACT'
    stripe.operation = 'LESS_THAN'
    points.operation = 'MULTIPLY'
    teeth.operation = 'MAXIMUM'
    tooth_mix.data_type = 'RGBA'
    fuzz_mix.data_type = 'RGBA'
    fuzz_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], tooth_grid.inputs['Vector'])
    links.new(tooth_grid.outputs['Vector'], split.inputs['Vector'])
    links.new(split.outputs['X'], frac_x.inputs['Value'])
    links.new(split.outputs['Y'], frac_y.inputs['Value'])
    links.new(frac_x.outputs['Value'], left.inputs['Value'])
    links.new(frac_y.outputs['Value'], low.inputs['Value'])
    links.new(left.outputs['Value'], solid.inputs['Value'])
    links.new(low.outputs['Value'], solid.inputs['Value_001'])
    links.new(left.outputs['Value'], differ.inputs['Value'])
    links.new(low.outputs['Value'], differ.inputs['Value_001'])
    links.new(differ.outputs['Value'], odd.inputs['Value'])
    links.new(frac_x.outputs['Value'], diag_sum.inputs['Value'])
    links.new(frac_y.outputs['Value'], diag_sum.inputs['Value_001'])
    links.new(diag_sum.outputs['Value'], diag_freq.inputs['Value'])
    links.new(diag_freq.outputs['Value'], diag.inputs['Value'])
    links.new(diag.outputs['Value'], stripe.inputs['Value'])
    links.new(odd.outputs['Value'], points.inputs['Value'])
    links.new(stripe.outputs['Value'], points.inputs['Value_001'])
    links.new(solid.outputs['Value'], teeth.inputs['Value'])
    links.new(points.outputs['Value'], teeth.inputs['Value_001'])
    links.new(teeth.outputs['Value'], tooth_mix.inputs['Factor'])
    links.new(coords.outputs['Object'], fuzz.inputs['Vector'])
    links.new(tooth_mix.outputs['Result'], fuzz_mix.inputs['A'])
    links.new(fuzz.outputs['Color'], fuzz_mix.inputs['B'])
    links.new(fuzz.outputs['Fac'], bump.inputs['Height'])
    links.new(fuzz_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    tooth_grid.inputs['Scale'].default_value = [9.0, 9.0, 1.0]
    left.inputs['Value_001'].default_value = 0.5
    low.inputs['Value_001'].default_value = 0.5
    diag_freq.inputs['Value_001'].default_value = 2.0
    stripe.inputs['Value_001'].default_value = 0.5
    tooth_mix.inputs['A'].default_value = [0.791, 0.761, 0.687, 1.0]
    tooth_mix.inputs['B'].default_value = [0.01, 0.01, 0.01, 1.0]
    fuzz.inputs['Scale'].default_value = 250.0
    fuzz.inputs['Detail'].default_value = 4.0
    fuzz.inputs['Roughness'].default_value = 0.5
    fuzz_mix.inputs['Factor'].default_value = 0.1
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.25
    bsdf.inputs['Sheen Weight'].default_value = 0.5

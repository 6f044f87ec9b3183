# matfarm: dialect=named blender=5.0
# family: fabric
# name: Grey Herringbone Tweed
# tags: fabric, herringbone, tweed, twill, wool, grey, charcoal, coat
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    column_grid = nodes.new('ShaderNodeMapping')
    split = nodes.new('ShaderNodeSeparateXYZ')
    column = nodes.new('ShaderNodeMath')
    parity = nodes.new('ShaderNodeMath')
    sign = nodes.new('ShaderNodeMath')
    slope = nodes.new('ShaderNodeMath')
    ridge_freq = nodes.new('ShaderNodeMath')
    ridge = nodes.new('ShaderNodeMath')
    twill = nodes.new('ShaderNodeMapRange')
    flecks = nodes.new('ShaderNodeTexNoise')
    yarn = nodes.new('ShaderNodeMath')
    yarn_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    column.operation = 'FLOOR'
    parity.operation = 'FLOORED_MODULO'
    sign.operation = 'MULTIPLY_ADD'
    slope.operation = 'MULTIPLY_ADD'
    ridge_freq.operation = 'MULTIPLY'
    ridge.operation = 'SINE'
    yarn.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], column_grid.inputs['Vector'])
    links.new(column_grid.outputs['Vector'], split.inputs['Vector'])
    links.new(split.outputs['X'], column.inputs['Value'])
    links.new(column.outputs['Value'], parity.inputs['Value'])
    links.new(parity.outputs['Value'], sign.inputs['Value'])
    links.new(split.outputs['X'], slope.inputs['Value'])
    links.new(sign.outputs['Value'], slope.inputs['Value_001'])
    links.new(split.outputs['Y'], slope.inputs['Value_002'])
    links.new(slope.outputs['Value'], ridge_freq.inputs['Value'])
    links.new(ridge_freq.outputs['Value'], ridge.inputs['Value'])
    links.new(ridge.outputs['Value'], twill.inputs['Value'])
    links.new(coords.outputs['Object'], flecks.inputs['Vector'])
    links.new(flecks.outputs['Fac'], yarn.inputs['Value'])
    links.new(twill.outputs['Result'], yarn.inputs['Value_002'])
    links.new(yarn.outputs['Value'], yarn_ramp.inputs['Fac'])
    links.new(twill.outputs['Result'], bump.inputs['Height'])
    links.new(yarn_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    column_grid.inputs['Scale'].default_value = [16.0, 16.0, 1.0]
    parity.inputs['Value_001'].default_value = 2.0
    sign.inputs['Value_001'].default_value = -2.0
    sign.inputs['Value_002'].default_value = 1.0
    ridge_freq.inputs['Value_001'].default_value = 18.85
    twill.inputs['From Min'].default_value = -1.0
    twill.inputs['From Max'].default_value = 1.0
    twill.inputs['To Min'].default_value = 0.0
    twill.inputs['To Max'].default_value = 1.0
    flecks.inputs['Scale'].default_value = 180.0
    flecks.inputs['Detail'].default_value = 5.0
    flecks.inputs['Roughness'].default_value = 0.5
    yarn.inputs['Value_001'].default_value = 0.25
    yarn_ramp.color_ramp.elements[0].position = 0.2
    yarn_ramp.color_ramp.elements[0].color = [0.019, 0.019, 0.019, 1.0]
    yarn_ramp.color_ramp.elements[1].position = 0.6
    yarn_ramp.color_ramp.elements[1].color = [0.112, 0.107, 0.098, 1.0]
    stop = yarn_ramp.color_ramp.elements.new(1.0)
    stop.color = [0.323, 0.305, 0.27, 1.0]
    bump.inputs['Strength'].default_value = 0.7
    bump.inputs['Distance'].default_value = 0.004
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.2
    bsdf.inputs['Sheen Weight'].default_value = 0.3

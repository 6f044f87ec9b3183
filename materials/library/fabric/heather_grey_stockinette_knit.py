# matfarm: dialect=named blender=5.0
# family: fabric
# name: Heather Grey Stockinette Knit
# tags: fabric, knit, stockinette, jersey, sweater, wool, grey, heather, soft
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stitch_grid = nodes.new('ShaderNodeMapping')
    split = nodes.new('ShaderNodeSeparateXYZ')
    column = nodes.new('ShaderNodeMath')
    centred = nodes.new('ShaderNodeMath')
    lean = nodes.new('ShaderNodeMath')
    vee = nodes.new('ShaderNodeMath')
    along = nodes.new('ShaderNodeMath')
    across = nodes.new('ShaderNodeMath')
    loop = nodes.new('ShaderNodeMath')
    loop_scale = nodes.new('ShaderNodeMath')
    plump = nodes.new('ShaderNodeMath')
    heather = nodes.new('ShaderNodeTexNoise')
    fibre = nodes.new('ShaderNodeMath')
    yarn_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    column.operation = 'FRACT'
    centred.operation = 'SUBTRACT'
    lean.operation = 'ABSOLUTE'
    vee.operation = 'MULTIPLY_ADD'
    along.operation = 'PINGPONG'
    across.operation = 'PINGPONG'
    loop.operation = 'MULTIPLY'
    loop_scale.operation = 'MULTIPLY'
    plump.operation = 'POWER'
    fibre.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], stitch_grid.inputs['Vector'])
    links.new(stitch_grid.outputs['Vector'], split.inputs['Vector'])
    links.new(split.outputs['X'], column.inputs['Value'])
    links.new(column.outputs['Value'], centred.inputs['Value'])
    links.new(centred.outputs['Value'], lean.inputs['Value'])
    links.new(lean.outputs['Value'], vee.inputs['Value'])
    links.new(split.outputs['Y'], vee.inputs['Value_002'])
    links.new(vee.outputs['Value'], along.inputs['Value'])
    links.new(split.outputs['X'], across.inputs['Value'])
    links.new(along.outputs['Value'], loop.inputs['Value'])
    links.new(across.outputs['Value'], loop.inputs['Value_001'])
    links.new(loop.outputs['Value'], loop_scale.inputs['Value'])
    links.new(loop_scale.outputs['Value'], plump.inputs['Value'])
    links.new(coords.outputs['Object'], heather.inputs['Vector'])
    links.new(heather.outputs['Fac'], fibre.inputs['Value'])
    links.new(plump.outputs['Value'], fibre.inputs['Value_002'])
    links.new(fibre.outputs['Value'], yarn_ramp.inputs['Fac'])
    links.new(plump.outputs['Value'], bump.inputs['Height'])
    links.new(yarn_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stitch_grid.inputs['Scale'].default_value = [22.0, 28.0, 1.0]
    centred.inputs['Value_001'].default_value = 0.5
    vee.inputs['Value_001'].default_value = 1.4
    along.inputs['Value_001'].default_value = 0.5
    across.inputs['Value_001'].default_value = 0.25
    loop_scale.inputs['Value_001'].default_value = 8.0
    plump.inputs['Value_001'].default_value = 0.5
    heather.inputs['Scale'].default_value = 90.0
    heather.inputs['Detail'].default_value = 4.0
    heather.inputs['Roughness'].default_value = 0.5
    fibre.inputs['Value_001'].default_value = 0.2
    yarn_ramp.color_ramp.elements[0].position = 0.15
    yarn_ramp.color_ramp.elements[0].color = [0.023, 0.023, 0.023, 1.0]
    yarn_ramp.color_ramp.elements[1].position = 0.55
    yarn_ramp.color_ramp.elements[1].color = [0.195, 0.195, 0.184, 1.0]
    stop = yarn_ramp.color_ramp.elements.new(1.0)
    stop.color = [0.392, 0.386, 0.366, 1.0]
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.008
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.2
    bsdf.inputs['Sheen Weight'].default_value = 0.3
    bsdf.inputs['Sheen Roughness'].default_value = 0.4

# matfarm: dialect=named blender=5.0
# family: fabric
# name: Chunky Knit Wool
# tags: fabric, knit, wool, chunky, stockinette, blanket, cream, soft
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grid = nodes.new('ShaderNodeMapping')
    split = nodes.new('ShaderNodeSeparateXYZ')
    column = nodes.new('ShaderNodeMath')
    centred = nodes.new('ShaderNodeMath')
    lean = nodes.new('ShaderNodeMath')
    slant = nodes.new('ShaderNodeMath')
    row = nodes.new('ShaderNodeMath')
    half = nodes.new('ShaderNodeMath')
    across = nodes.new('ShaderNodeMath')
    across_arc = nodes.new('ShaderNodeMath')
    along_arc = nodes.new('ShaderNodeMath')
    loop = nodes.new('ShaderNodeMath')
    plump = nodes.new('ShaderNodeMath')
    fuzz = nodes.new('ShaderNodeTexNoise')
    yarn = nodes.new('ShaderNodeMath')
    yarn_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    column.operation = 'FRACT'
    centred.operation = 'SUBTRACT'
    lean.operation = 'ABSOLUTE'
    slant.operation = 'MULTIPLY_ADD'
    row.operation = 'PINGPONG'
    half.operation = 'MULTIPLY'
    across.operation = 'PINGPONG'
    across_arc.operation = 'MULTIPLY'
    along_arc.operation = 'MULTIPLY'
    loop.operation = 'MULTIPLY'
    plump.operation = 'POWER'
    yarn.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], grid.inputs['Vector'])
    links.new(grid.outputs['Vector'], split.inputs['Vector'])
    links.new(split.outputs['X'], column.inputs['Value'])
    links.new(column.outputs['Value'], centred.inputs['Value'])
    links.new(centred.outputs['Value'], lean.inputs['Value'])
    links.new(lean.outputs['Value'], slant.inputs['Value'])
    links.new(split.outputs['Y'], slant.inputs['Value_002'])
    links.new(slant.outputs['Value'], row.inputs['Value'])
    links.new(split.outputs['X'], half.inputs['Value'])
    links.new(half.outputs['Value'], across.inputs['Value'])
    links.new(across.outputs['Value'], across_arc.inputs['Value'])
    links.new(row.outputs['Value'], along_arc.inputs['Value'])
    links.new(across_arc.outputs['Value'], loop.inputs['Value'])
    links.new(along_arc.outputs['Value'], loop.inputs['Value_001'])
    links.new(loop.outputs['Value'], plump.inputs['Value'])
    links.new(grid.outputs['Vector'], fuzz.inputs['Vector'])
    links.new(fuzz.outputs['Fac'], yarn.inputs['Value'])
    links.new(plump.outputs['Value'], yarn.inputs['Value_002'])
    links.new(yarn.outputs['Value'], yarn_ramp.inputs['Fac'])
    links.new(yarn_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(yarn.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grid.inputs['Scale'].default_value = [14.0, 19.0, 1.0]
    centred.inputs['Value_001'].default_value = 0.5
    slant.inputs['Value_001'].default_value = 0.9
    row.inputs['Value_001'].default_value = 0.5
    half.inputs['Value_001'].default_value = 2.0
    across.inputs['Value_001'].default_value = 0.5
    across_arc.inputs['Value_001'].default_value = 2.0
    along_arc.inputs['Value_001'].default_value = 2.0
    plump.inputs['Value_001'].default_value = 0.6
    fuzz.inputs['Scale'].default_value = 2.0
    fuzz.inputs['Detail'].default_value = 8.0
    fuzz.inputs['Roughness'].default_value = 0.7
    yarn.inputs['Value_001'].default_value = 0.35
    yarn_ramp.color_ramp.elements[0].position = 0.15
    yarn_ramp.color_ramp.elements[0].color = [0.08, 0.06, 0.04, 1.0]
    yarn_ramp.color_ramp.elements[1].position = 0.9
    yarn_ramp.color_ramp.elements[1].color = [0.6, 0.5, 0.36, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Sheen Weight'].default_value = 0.6
    bsdf.inputs['Sheen Roughness'].default_value = 0.4
    bsdf.inputs['Specular IOR Level'].default_value = 0.2
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.01

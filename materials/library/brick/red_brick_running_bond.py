# matfarm: dialect=named blender=5.0
# family: brick
# name: Red Brick Running Bond
# tags: brick, red, running bond, mortar, wall, masonry
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    bricks = nodes.new('ShaderNodeTexBrick')
    clay = nodes.new('ShaderNodeTexNoise')
    clay_ramp = nodes.new('ShaderNodeValToRGB')
    grime = nodes.new('ShaderNodeTexNoise')
    grime_ramp = nodes.new('ShaderNodeValToRGB')
    grime_mix = nodes.new('ShaderNodeMix')
    pores = nodes.new('ShaderNodeTexVoronoi')
    pore_ramp = nodes.new('ShaderNodeValToRGB')
    pore_mix = nodes.new('ShaderNodeMix')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    grime_mix.data_type = 'RGBA'
    pore_mix.data_type = 'RGBA'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'
    grime_mix.blend_type = 'MULTIPLY'
    pore_mix.blend_type = 'MULTIPLY'
    bricks.offset = 0.5
    bricks.offset_frequency = 2

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], bricks.inputs['Vector'])
    links.new(mapping.outputs['Vector'], clay.inputs['Vector'])
    links.new(mapping.outputs['Vector'], grime.inputs['Vector'])
    links.new(mapping.outputs['Vector'], pores.inputs['Vector'])
    links.new(clay.outputs['Fac'], clay_ramp.inputs['Fac'])
    links.new(clay_ramp.outputs['Color'], bricks.inputs['Color1'])
    links.new(grime.outputs['Fac'], grime_ramp.inputs['Fac'])
    links.new(bricks.outputs['Color'], grime_mix.inputs['A'])
    links.new(grime_ramp.outputs['Color'], grime_mix.inputs['B'])
    links.new(pores.outputs['Distance'], pore_ramp.inputs['Fac'])
    links.new(grime_mix.outputs['Result'], pore_mix.inputs['A'])
    links.new(pore_ramp.outputs['Color'], pore_mix.inputs['B'])
    links.new(pore_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bricks.outputs['Fac'], face.inputs['Value_001'])
    links.new(clay.outputs['Fac'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(bricks.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Scale'].default_value = [1.0, 1.0, 1.0]
    bricks.inputs['Scale'].default_value = 1.0
    bricks.inputs['Brick Width'].default_value = 0.235
    bricks.inputs['Row Height'].default_value = 0.075
    bricks.inputs['Mortar Size'].default_value = 0.009
    bricks.inputs['Mortar Smooth'].default_value = 0.15
    bricks.inputs['Bias'].default_value = -0.1
    bricks.inputs['Color2'].default_value = [0.16, 0.045, 0.028, 1.0]
    bricks.inputs['Mortar'].default_value = [0.42, 0.40, 0.36, 1.0]
    clay.inputs['Scale'].default_value = 9.0
    clay.inputs['Detail'].default_value = 8.0
    clay.inputs['Roughness'].default_value = 0.6
    clay_ramp.color_ramp.elements[0].position = 0.3
    clay_ramp.color_ramp.elements[0].color = [0.22, 0.06, 0.035, 1.0]
    clay_ramp.color_ramp.elements[1].position = 0.7
    clay_ramp.color_ramp.elements[1].color = [0.38, 0.11, 0.06, 1.0]
    grime.inputs['Scale'].default_value = 2.5
    grime.inputs['Detail'].default_value = 6.0
    grime_ramp.color_ramp.elements[0].position = 0.45
    grime_ramp.color_ramp.elements[0].color = [1.0, 1.0, 1.0, 1.0]
    grime_ramp.color_ramp.elements[1].position = 0.75
    grime_ramp.color_ramp.elements[1].color = [0.55, 0.5, 0.45, 1.0]
    grime_mix.inputs['Factor'].default_value = 0.8
    pores.inputs['Scale'].default_value = 140.0
    pore_ramp.color_ramp.elements[0].position = 0.0
    pore_ramp.color_ramp.elements[0].color = [0.35, 0.3, 0.28, 1.0]
    pore_ramp.color_ramp.elements[1].position = 0.18
    pore_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    pore_mix.inputs['Factor'].default_value = 0.7
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.25
    rough.inputs['To Min'].default_value = 0.82
    rough.inputs['To Max'].default_value = 0.97
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.01

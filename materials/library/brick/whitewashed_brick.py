# matfarm: dialect=named blender=5.0
# family: brick
# name: Whitewashed Brick
# tags: brick, white, painted, whitewash, limewash, worn, wall
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    bricks = nodes.new('ShaderNodeTexBrick')
    wear = nodes.new('ShaderNodeTexNoise')
    wear_ramp = nodes.new('ShaderNodeValToRGB')
    paint_mask = nodes.new('ShaderNodeMath')
    paint_mix = nodes.new('ShaderNodeMix')
    wash = nodes.new('ShaderNodeTexNoise')
    wash_ramp = nodes.new('ShaderNodeValToRGB')
    rough = nodes.new('ShaderNodeMapRange')
    face = nodes.new('ShaderNodeMath')
    paint_height = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    paint_mix.data_type = 'RGBA'
    paint_mask.operation = 'MAXIMUM'
    face.operation = 'SUBTRACT'
    paint_height.operation = 'MULTIPLY'
    relief.operation = 'MULTIPLY_ADD'
    bricks.offset = 0.5
    bricks.offset_frequency = 2

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], bricks.inputs['Vector'])
    links.new(mapping.outputs['Vector'], wear.inputs['Vector'])
    links.new(mapping.outputs['Vector'], wash.inputs['Vector'])
    links.new(wear.outputs['Fac'], wear_ramp.inputs['Fac'])
    links.new(wear_ramp.outputs['Color'], paint_mask.inputs['Value'])
    links.new(bricks.outputs['Fac'], paint_mask.inputs['Value_001'])
    links.new(wash.outputs['Fac'], wash_ramp.inputs['Fac'])
    links.new(paint_mask.outputs['Value'], paint_mix.inputs['Factor'])
    links.new(bricks.outputs['Color'], paint_mix.inputs['A'])
    links.new(wash_ramp.outputs['Color'], paint_mix.inputs['B'])
    links.new(paint_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(paint_mask.outputs['Value'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bricks.outputs['Fac'], face.inputs['Value_001'])
    links.new(paint_mask.outputs['Value'], paint_height.inputs['Value'])
    links.new(paint_height.outputs['Value'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    bricks.inputs['Scale'].default_value = 1.0
    bricks.inputs['Brick Width'].default_value = 0.23
    bricks.inputs['Row Height'].default_value = 0.078
    bricks.inputs['Mortar Size'].default_value = 0.011
    bricks.inputs['Mortar Smooth'].default_value = 0.3
    bricks.inputs['Bias'].default_value = 0.0
    bricks.inputs['Color1'].default_value = [0.36, 0.12, 0.07, 1.0]
    bricks.inputs['Color2'].default_value = [0.22, 0.07, 0.045, 1.0]
    bricks.inputs['Mortar'].default_value = [0.5, 0.48, 0.44, 1.0]
    wear.inputs['Scale'].default_value = 3.5
    wear.inputs['Detail'].default_value = 10.0
    wear.inputs['Roughness'].default_value = 0.68
    wear_ramp.color_ramp.elements[0].position = 0.47
    wear_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    wear_ramp.color_ramp.elements[1].position = 0.52
    wear_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    wash.inputs['Scale'].default_value = 25.0
    wash.inputs['Detail'].default_value = 5.0
    wash_ramp.color_ramp.elements[0].position = 0.3
    wash_ramp.color_ramp.elements[0].color = [0.62, 0.6, 0.56, 1.0]
    wash_ramp.color_ramp.elements[1].position = 0.7
    wash_ramp.color_ramp.elements[1].color = [0.82, 0.81, 0.78, 1.0]
    rough.inputs['To Min'].default_value = 0.9
    rough.inputs['To Max'].default_value = 0.75
    face.inputs['Value'].default_value = 1.0
    paint_height.inputs['Value_001'].default_value = 0.2
    relief.inputs['Value_001'].default_value = 1.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.01

# matfarm: dialect=named blender=5.0
# family: brick
# name: Painted White Brick
# tags: brick, white, painted, satin, interior, loft, running bond, even paint, wall
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    bricks = nodes.new('ShaderNodeTexBrick')
    texture = nodes.new('ShaderNodeTexNoise')
    pores = nodes.new('ShaderNodeTexVoronoi')
    paint_ramp = nodes.new('ShaderNodeValToRGB')
    shade = nodes.new('ShaderNodeMapRange')
    shade_mix = nodes.new('ShaderNodeMix')
    profile = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    bricks.offset = 0.5
    bricks.offset_frequency = 2
    pores.feature = 'F1'
    shade_mix.data_type = 'RGBA'
    shade_mix.blend_type = 'MULTIPLY'
    profile.operation = 'SUBTRACT'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], bricks.inputs['Vector'])
    links.new(coords.outputs['Object'], texture.inputs['Vector'])
    links.new(coords.outputs['Object'], pores.inputs['Vector'])
    links.new(texture.outputs['Fac'], paint_ramp.inputs['Fac'])
    links.new(bricks.outputs['Fac'], shade.inputs['Value'])
    links.new(paint_ramp.outputs['Color'], shade_mix.inputs['A'])
    links.new(shade.outputs['Result'], shade_mix.inputs['B'])
    links.new(shade_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bricks.outputs['Fac'], profile.inputs['Value_001'])
    links.new(pores.outputs['Distance'], height.inputs['Value'])
    links.new(profile.outputs['Value'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    bricks.inputs['Scale'].default_value = 1.0
    bricks.inputs['Brick Width'].default_value = 0.23
    bricks.inputs['Row Height'].default_value = 0.075
    bricks.inputs['Mortar Size'].default_value = 0.01
    bricks.inputs['Mortar Smooth'].default_value = 0.8
    bricks.inputs['Bias'].default_value = 0.0
    texture.inputs['Scale'].default_value = 6.0
    texture.inputs['Detail'].default_value = 6.0
    pores.inputs['Scale'].default_value = 90.0
    paint_ramp.color_ramp.elements[0].position = 0.3
    paint_ramp.color_ramp.elements[0].color = [0.68, 0.68, 0.66, 1.0]
    paint_ramp.color_ramp.elements[1].position = 0.7
    paint_ramp.color_ramp.elements[1].color = [0.78, 0.78, 0.76, 1.0]
    shade.inputs['To Min'].default_value = 1.0
    shade.inputs['To Max'].default_value = 0.7
    shade_mix.inputs['Factor'].default_value = 1.0
    profile.inputs['Value'].default_value = 1.0
    height.inputs['Value_001'].default_value = 0.15
    bsdf.inputs['Roughness'].default_value = 0.5
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.9
    bump.inputs['Distance'].default_value = 0.01

# matfarm: dialect=named blender=5.0
# family: leather
# name: Tufted Cream Leather
# tags: leather, cream, white, tufted, buttoned, diamond, upholstery, headboard, satin
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    diamond_grid = nodes.new('ShaderNodeMapping')
    cushions = nodes.new('ShaderNodeTexVoronoi')
    dome = nodes.new('ShaderNodeMath')
    pleats = nodes.new('ShaderNodeTexVoronoi')
    pleat = nodes.new('ShaderNodeMapRange')
    puff = nodes.new('ShaderNodeMath')
    body = nodes.new('ShaderNodeMath')
    button_grid = nodes.new('ShaderNodeMapping')
    buttons = nodes.new('ShaderNodeTexVoronoi')
    button = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    wrinkle = nodes.new('ShaderNodeTexNoise')
    relief = nodes.new('ShaderNodeMath')
    shade_ramp = nodes.new('ShaderNodeValToRGB')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    dome.operation = 'POWER'
    pleats.feature = 'DISTANCE_TO_EDGE'
    puff.operation = 'MULTIPLY_ADD'
    body.operation = 'MULTIPLY'
    height.operation = 'MAXIMUM'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], diamond_grid.inputs['Vector'])
    links.new(diamond_grid.outputs['Vector'], cushions.inputs['Vector'])
    links.new(cushions.outputs['Distance'], dome.inputs['Value'])
    links.new(diamond_grid.outputs['Vector'], pleats.inputs['Vector'])
    links.new(pleats.outputs['Distance'], pleat.inputs['Value'])
    links.new(dome.outputs['Value'], puff.inputs['Value'])
    links.new(puff.outputs['Value'], body.inputs['Value'])
    links.new(pleat.outputs['Result'], body.inputs['Value_001'])
    links.new(diamond_grid.outputs['Vector'], button_grid.inputs['Vector'])
    links.new(button_grid.outputs['Vector'], buttons.inputs['Vector'])
    links.new(buttons.outputs['Distance'], button.inputs['Value'])
    links.new(body.outputs['Value'], height.inputs['Value'])
    links.new(button.outputs['Result'], height.inputs['Value_001'])
    links.new(coords.outputs['Object'], wrinkle.inputs['Vector'])
    links.new(wrinkle.outputs['Fac'], relief.inputs['Value'])
    links.new(height.outputs['Value'], relief.inputs['Value_002'])
    links.new(height.outputs['Value'], shade_ramp.inputs['Fac'])
    links.new(height.outputs['Value'], rough.inputs['Value'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(shade_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    diamond_grid.inputs['Rotation'].default_value = [0.0, 0.0, 0.7854]
    diamond_grid.inputs['Scale'].default_value = [4.5, 4.5, 4.5]
    cushions.inputs['Scale'].default_value = 1.0
    cushions.inputs['Randomness'].default_value = 0.0
    dome.inputs['Value_001'].default_value = 2.0
    pleats.inputs['Scale'].default_value = 1.0
    pleats.inputs['Randomness'].default_value = 0.0
    pleat.inputs['From Min'].default_value = 0.0
    pleat.inputs['From Max'].default_value = 0.05
    pleat.inputs['To Min'].default_value = 0.4
    pleat.inputs['To Max'].default_value = 1.0
    puff.inputs['Value_001'].default_value = -1.7
    puff.inputs['Value_002'].default_value = 1.0
    button_grid.inputs['Location'].default_value = [0.5, 0.5, 0.0]
    buttons.inputs['Scale'].default_value = 1.0
    buttons.inputs['Randomness'].default_value = 0.0
    button.inputs['From Min'].default_value = 0.06
    button.inputs['From Max'].default_value = 0.085
    button.inputs['To Min'].default_value = 0.7
    button.inputs['To Max'].default_value = 0.0
    wrinkle.inputs['Scale'].default_value = 90.0
    wrinkle.inputs['Detail'].default_value = 3.0
    wrinkle.inputs['Roughness'].default_value = 0.5
    relief.inputs['Value_001'].default_value = 0.04
    shade_ramp.color_ramp.elements[0].position = 0.0
    shade_ramp.color_ramp.elements[0].color = [0.042, 0.031, 0.021, 1.0]
    shade_ramp.color_ramp.elements[1].position = 0.55
    shade_ramp.color_ramp.elements[1].color = [0.332, 0.27, 0.181, 1.0]
    stop = shade_ramp.color_ramp.elements.new(0.95)
    stop.color = [0.863, 0.791, 0.651, 1.0]
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.55
    rough.inputs['To Max'].default_value = 0.4
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.02
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

# matfarm: dialect=named blender=5.0
# family: tiles
# name: White Penny Round Tiles
# tags: tiles, penny round, mosaic, circles, white, glossy, ceramic, grey grout, bathroom floor
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    rows = nodes.new('ShaderNodeMapping')
    pennies = nodes.new('ShaderNodeTexVoronoi')
    disc = nodes.new('ShaderNodeMapRange')
    dome = nodes.new('ShaderNodeMapRange')
    tint = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    pennies.feature = 'F1'
    surface.data_type = 'RGBA'

    links.new(coords.outputs['Object'], rows.inputs['Vector'])
    links.new(rows.outputs['Vector'], pennies.inputs['Vector'])
    links.new(pennies.outputs['Distance'], disc.inputs['Value'])
    links.new(pennies.outputs['Distance'], dome.inputs['Value'])
    links.new(pennies.outputs['Color'], tint.inputs['Fac'])
    links.new(disc.outputs['Result'], surface.inputs['Factor'])
    links.new(tint.outputs['Color'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(disc.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(dome.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    rows.inputs['Scale'].default_value = [18.0, 18.0, 1.0]
    pennies.inputs['Scale'].default_value = 1.0
    pennies.inputs['Randomness'].default_value = 0.05
    disc.inputs['From Min'].default_value = 0.45
    disc.inputs['From Max'].default_value = 0.42
    dome.inputs['From Min'].default_value = 0.46
    dome.inputs['From Max'].default_value = 0.3
    tint.color_ramp.elements[0].position = 0.0
    tint.color_ramp.elements[0].color = [0.66, 0.66, 0.64, 1.0]
    tint.color_ramp.elements[1].position = 1.0
    tint.color_ramp.elements[1].color = [0.8, 0.8, 0.78, 1.0]
    surface.inputs['A'].default_value = [0.2, 0.2, 0.19, 1.0]
    rough.inputs['To Min'].default_value = 0.85
    rough.inputs['To Max'].default_value = 0.08
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.3
    bsdf.inputs['Coat Roughness'].default_value = 0.04
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.003

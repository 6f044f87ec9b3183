# matfarm: dialect=named blender=5.0
# family: ground
# name: Moss on Stone
# tags: ground, moss, stone, rock, green, grey, mossy, damp, forest, patches
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    rock = nodes.new('ShaderNodeTexVoronoi')
    rock_noise = nodes.new('ShaderNodeTexNoise')
    rock_height = nodes.new('ShaderNodeMath')
    rock_ramp = nodes.new('ShaderNodeValToRGB')
    spread = nodes.new('ShaderNodeTexNoise')
    moss_amt = nodes.new('ShaderNodeMath')
    moss_mask = nodes.new('ShaderNodeMapRange')
    tufts = nodes.new('ShaderNodeTexVoronoi')
    moss_ramp = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    rock.feature = 'F1'
    rock_height.operation = 'MULTIPLY_ADD'
    moss_amt.operation = 'MULTIPLY_ADD'
    tufts.feature = 'F1'
    surface.data_type = 'RGBA'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], rock.inputs['Vector'])
    links.new(coords.outputs['Object'], rock_noise.inputs['Vector'])
    links.new(rock.outputs['Distance'], rock_height.inputs['Value'])
    links.new(rock_noise.outputs['Fac'], rock_height.inputs['Value_002'])
    links.new(rock_height.outputs['Value'], rock_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], spread.inputs['Vector'])
    links.new(rock_height.outputs['Value'], moss_amt.inputs['Value'])
    links.new(spread.outputs['Fac'], moss_amt.inputs['Value_002'])
    links.new(moss_amt.outputs['Value'], moss_mask.inputs['Value'])
    links.new(coords.outputs['Object'], tufts.inputs['Vector'])
    links.new(tufts.outputs['Distance'], moss_ramp.inputs['Fac'])
    links.new(moss_mask.outputs['Result'], surface.inputs['Factor'])
    links.new(rock_ramp.outputs['Color'], surface.inputs['A'])
    links.new(moss_ramp.outputs['Color'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(moss_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(tufts.outputs['Distance'], height.inputs['Value'])
    links.new(moss_mask.outputs['Result'], height.inputs['Value_001'])
    links.new(rock_height.outputs['Value'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    rock.inputs['Scale'].default_value = 3.0
    rock_noise.inputs['Scale'].default_value = 10.0
    rock_noise.inputs['Detail'].default_value = 10.0
    rock_noise.inputs['Roughness'].default_value = 0.65
    rock_height.inputs['Value_001'].default_value = 0.5
    rock_ramp.color_ramp.elements[0].position = 0.3
    rock_ramp.color_ramp.elements[0].color = [0.045, 0.045, 0.042, 1.0]
    rock_ramp.color_ramp.elements[1].position = 0.9
    rock_ramp.color_ramp.elements[1].color = [0.19, 0.185, 0.175, 1.0]
    spread.inputs['Scale'].default_value = 2.5
    spread.inputs['Detail'].default_value = 8.0
    spread.inputs['Roughness'].default_value = 0.7
    moss_amt.inputs['Value_001'].default_value = -0.5
    moss_mask.inputs['From Min'].default_value = 0.02
    moss_mask.inputs['From Max'].default_value = 0.1
    tufts.inputs['Scale'].default_value = 140.0
    moss_ramp.color_ramp.elements[0].position = 0.0
    moss_ramp.color_ramp.elements[0].color = [0.1, 0.2, 0.02, 1.0]
    moss_ramp.color_ramp.elements[1].position = 0.9
    moss_ramp.color_ramp.elements[1].color = [0.015, 0.04, 0.005, 1.0]
    rough.inputs['To Min'].default_value = 0.6
    rough.inputs['To Max'].default_value = 0.95
    height.inputs['Value_001'].default_value = -0.1
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.01

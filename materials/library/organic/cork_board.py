# matfarm: dialect=named blender=5.0
# family: organic
# name: Cork Board
# tags: organic, cork, board, granulated, pinboard, tan, brown, porous, matte
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    granules = nodes.new('ShaderNodeTexVoronoi')
    granule_ramp = nodes.new('ShaderNodeValToRGB')
    granule_edges = nodes.new('ShaderNodeTexVoronoi')
    pore = nodes.new('ShaderNodeMapRange')
    pore_dark = nodes.new('ShaderNodeMath')
    pore_mix = nodes.new('ShaderNodeMix')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    granule_edges.feature = 'DISTANCE_TO_EDGE'
    pore_dark.operation = 'MULTIPLY'
    pore_mix.data_type = 'RGBA'
    height.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], granules.inputs['Vector'])
    links.new(granules.outputs['Color'], granule_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], granule_edges.inputs['Vector'])
    links.new(granule_edges.outputs['Distance'], pore.inputs['Value'])
    links.new(pore.outputs['Result'], pore_dark.inputs['Value'])
    links.new(pore_dark.outputs['Value'], pore_mix.inputs['Factor'])
    links.new(granule_ramp.outputs['Color'], pore_mix.inputs['A'])
    links.new(pore.outputs['Result'], height.inputs['Value_001'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(pore_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    granules.inputs['Scale'].default_value = 180.0
    granules.inputs['Randomness'].default_value = 1.0
    granule_ramp.color_ramp.elements[0].position = 0.0
    granule_ramp.color_ramp.elements[0].color = [0.195, 0.076, 0.023, 1.0]
    granule_ramp.color_ramp.elements[1].position = 0.35
    granule_ramp.color_ramp.elements[1].color = [0.352, 0.144, 0.045, 1.0]
    stop = granule_ramp.color_ramp.elements.new(0.65)
    stop.color = [0.485, 0.235, 0.084, 1.0]
    stop = granule_ramp.color_ramp.elements.new(0.9)
    stop.color = [0.112, 0.042, 0.013, 1.0]
    granule_edges.inputs['Scale'].default_value = 180.0
    granule_edges.inputs['Randomness'].default_value = 1.0
    pore.inputs['From Min'].default_value = 0.0
    pore.inputs['From Max'].default_value = 0.08
    pore.inputs['To Min'].default_value = 1.0
    pore.inputs['To Max'].default_value = 0.0
    pore_dark.inputs['Value_001'].default_value = 0.8
    pore_mix.inputs['B'].default_value = [0.042, 0.018, 0.006, 1.0]
    height.inputs['Value'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3

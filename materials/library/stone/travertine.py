# matfarm: dialect=named blender=5.0
# family: stone
# name: Travertine
# tags: stone, travertine, beige, cream, pitted, holes, banded, honed, floor, tiles
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stretch = nodes.new('ShaderNodeMapping')
    bands = nodes.new('ShaderNodeTexNoise')
    band_ramp = nodes.new('ShaderNodeValToRGB')
    pores = nodes.new('ShaderNodeTexVoronoi')
    pore_size = nodes.new('ShaderNodeTexNoise')
    pore_edge = nodes.new('ShaderNodeMath')
    pore_mask = nodes.new('ShaderNodeMapRange')
    pore_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    pores.feature = 'F1'
    pore_edge.operation = 'MULTIPLY_ADD'
    pore_mix.data_type = 'RGBA'
    height.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], bands.inputs['Vector'])
    links.new(bands.outputs['Fac'], band_ramp.inputs['Fac'])
    links.new(stretch.outputs['Vector'], pores.inputs['Vector'])
    links.new(stretch.outputs['Vector'], pore_size.inputs['Vector'])
    links.new(pore_size.outputs['Fac'], pore_edge.inputs['Value'])
    links.new(pores.outputs['Distance'], pore_edge.inputs['Value_002'])
    links.new(pore_edge.outputs['Value'], pore_mask.inputs['Value'])
    links.new(pore_mask.outputs['Result'], pore_mix.inputs['Factor'])
    links.new(band_ramp.outputs['Color'], pore_mix.inputs['A'])
    links.new(pore_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(pore_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bands.outputs['Fac'], height.inputs['Value'])
    links.new(pore_mask.outputs['Result'], height.inputs['Value_001'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stretch.inputs['Scale'].default_value = [0.6, 2.5, 1.0]
    bands.inputs['Scale'].default_value = 3.0
    bands.inputs['Detail'].default_value = 8.0
    bands.inputs['Roughness'].default_value = 0.6
    band_ramp.color_ramp.elements[0].position = 0.3
    band_ramp.color_ramp.elements[0].color = [0.36, 0.26, 0.15, 1.0]
    band_ramp.color_ramp.elements[1].position = 0.72
    band_ramp.color_ramp.elements[1].color = [0.56, 0.45, 0.32, 1.0]
    stop = band_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.48, 0.37, 0.24, 1.0]
    pores.inputs['Scale'].default_value = 30.0
    pore_size.inputs['Scale'].default_value = 6.0
    pore_size.inputs['Detail'].default_value = 3.0
    pore_edge.inputs['Value_001'].default_value = 0.5
    pore_mask.inputs['From Min'].default_value = 0.5
    pore_mask.inputs['From Max'].default_value = 0.44
    pore_mix.inputs['B'].default_value = [0.12, 0.08, 0.045, 1.0]
    rough.inputs['To Min'].default_value = 0.45
    rough.inputs['To Max'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.003

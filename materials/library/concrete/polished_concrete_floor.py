# matfarm: dialect=named blender=5.0
# family: concrete
# name: Polished Concrete Floor
# tags: concrete, polished, grey, floor, aggregate, glossy, industrial, sealed
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mottle = nodes.new('ShaderNodeTexNoise')
    aggregate = nodes.new('ShaderNodeTexVoronoi')
    stone = nodes.new('ShaderNodeMapRange')
    mottle_ramp = nodes.new('ShaderNodeValToRGB')
    chip_ramp = nodes.new('ShaderNodeValToRGB')
    chip_show = nodes.new('ShaderNodeMath')
    chip_mix = nodes.new('ShaderNodeMix')
    pores = nodes.new('ShaderNodeTexNoise')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    chip_show.operation = 'MULTIPLY'
    chip_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], mottle.inputs['Vector'])
    links.new(coords.outputs['Object'], aggregate.inputs['Vector'])
    links.new(aggregate.outputs['Distance'], stone.inputs['Value'])
    links.new(mottle.outputs['Fac'], mottle_ramp.inputs['Fac'])
    links.new(aggregate.outputs['Color'], chip_ramp.inputs['Fac'])
    links.new(stone.outputs['Result'], chip_show.inputs['Value'])
    links.new(chip_show.outputs['Value'], chip_mix.inputs['Factor'])
    links.new(mottle_ramp.outputs['Color'], chip_mix.inputs['A'])
    links.new(chip_ramp.outputs['Color'], chip_mix.inputs['B'])
    links.new(coords.outputs['Object'], pores.inputs['Vector'])
    links.new(mottle.outputs['Fac'], rough.inputs['Value'])
    links.new(pores.outputs['Fac'], bump.inputs['Height'])
    links.new(chip_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mottle.inputs['Scale'].default_value = 2.5
    mottle.inputs['Detail'].default_value = 6.0
    mottle.inputs['Roughness'].default_value = 0.6
    aggregate.inputs['Scale'].default_value = 60.0
    aggregate.inputs['Randomness'].default_value = 1.0
    stone.inputs['From Min'].default_value = 0.18
    stone.inputs['From Max'].default_value = 0.24
    stone.inputs['To Min'].default_value = 1.0
    stone.inputs['To Max'].default_value = 0.0
    mottle_ramp.color_ramp.elements[0].position = 0.3
    mottle_ramp.color_ramp.elements[0].color = [0.159, 0.15, 0.136, 1.0]
    mottle_ramp.color_ramp.elements[1].position = 0.7
    mottle_ramp.color_ramp.elements[1].color = [0.254, 0.242, 0.22, 1.0]
    chip_ramp.color_ramp.elements[0].position = 0.0
    chip_ramp.color_ramp.elements[0].color = [0.076, 0.072, 0.067, 1.0]
    chip_ramp.color_ramp.elements[1].position = 0.5
    chip_ramp.color_ramp.elements[1].color = [0.342, 0.323, 0.287, 1.0]
    stop = chip_ramp.color_ramp.elements.new(1.0)
    stop.color = [0.539, 0.509, 0.451, 1.0]
    chip_show.inputs['Value_001'].default_value = 0.7
    pores.inputs['Scale'].default_value = 300.0
    pores.inputs['Detail'].default_value = 1.0
    pores.inputs['Roughness'].default_value = 0.5
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.12
    rough.inputs['To Max'].default_value = 0.28
    bump.inputs['Strength'].default_value = 0.05
    bump.inputs['Distance'].default_value = 0.001
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.4
    bsdf.inputs['Coat Roughness'].default_value = 0.08

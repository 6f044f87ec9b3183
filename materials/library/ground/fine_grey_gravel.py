# matfarm: dialect=named blender=5.0
# family: ground
# name: Fine Grey Gravel
# tags: ground, gravel, fine, grey, crushed stone, angular, chippings, driveway, path
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    chips = nodes.new('ShaderNodeTexVoronoi')
    chip_id = nodes.new('ShaderNodeTexVoronoi')
    facet = nodes.new('ShaderNodeMapRange')
    palette = nodes.new('ShaderNodeValToRGB')
    shade = nodes.new('ShaderNodeMix')
    dust = nodes.new('ShaderNodeTexNoise')
    dust_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    chips.feature = 'DISTANCE_TO_EDGE'
    chips.distance = 'CHEBYCHEV'
    chip_id.feature = 'F1'
    chip_id.distance = 'CHEBYCHEV'
    shade.data_type = 'RGBA'
    shade.blend_type = 'MULTIPLY'
    dust_mix.data_type = 'RGBA'
    dust_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], chips.inputs['Vector'])
    links.new(coords.outputs['Object'], chip_id.inputs['Vector'])
    links.new(chips.outputs['Distance'], facet.inputs['Value'])
    links.new(chip_id.outputs['Color'], palette.inputs['Fac'])
    links.new(palette.outputs['Color'], shade.inputs['A'])
    links.new(facet.outputs['Result'], shade.inputs['B'])
    links.new(coords.outputs['Object'], dust.inputs['Vector'])
    links.new(shade.outputs['Result'], dust_mix.inputs['A'])
    links.new(dust.outputs['Color'], dust_mix.inputs['B'])
    links.new(dust_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(facet.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    chips.inputs['Scale'].default_value = 40.0
    chips.inputs['Randomness'].default_value = 1.0
    chip_id.inputs['Scale'].default_value = 40.0
    chip_id.inputs['Randomness'].default_value = 1.0
    facet.inputs['From Min'].default_value = 0.0
    facet.inputs['From Max'].default_value = 0.25
    facet.inputs['To Min'].default_value = 0.15
    facet.inputs['To Max'].default_value = 1.0
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.1, 0.1, 0.1, 1.0]
    palette.color_ramp.elements[1].position = 1.0
    palette.color_ramp.elements[1].color = [0.42, 0.41, 0.4, 1.0]
    stop = palette.color_ramp.elements.new(0.4)
    stop.color = [0.22, 0.22, 0.23, 1.0]
    stop = palette.color_ramp.elements.new(0.7)
    stop.color = [0.3, 0.29, 0.28, 1.0]
    shade.inputs['Factor'].default_value = 1.0
    dust.inputs['Scale'].default_value = 4.0
    dust.inputs['Detail'].default_value = 5.0
    dust_mix.inputs['Factor'].default_value = 0.2
    bsdf.inputs['Roughness'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.005

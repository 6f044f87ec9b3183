# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Classic Terrazzo
# tags: ceramic, terrazzo, chips, aggregate, white, multicolour, polished, floor
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    chips = nodes.new('ShaderNodeTexVoronoi')
    chip_mask = nodes.new('ShaderNodeMapRange')
    chip_palette = nodes.new('ShaderNodeValToRGB')
    grit = nodes.new('ShaderNodeTexVoronoi')
    grit_mask = nodes.new('ShaderNodeMapRange')
    grit_palette = nodes.new('ShaderNodeValToRGB')
    cement = nodes.new('ShaderNodeTexNoise')
    cement_ramp = nodes.new('ShaderNodeValToRGB')
    grit_mix = nodes.new('ShaderNodeMix')
    chip_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'VECTOR'
    grit_mix.data_type = 'RGBA'
    chip_mix.data_type = 'RGBA'
    chip_palette.color_ramp.interpolation = 'CONSTANT'
    grit_palette.color_ramp.interpolation = 'CONSTANT'

    links.new(coords.outputs['Object'], warp.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(warp.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], chips.inputs['Vector'])
    links.new(warp_mix.outputs['Result'], grit.inputs['Vector'])
    links.new(coords.outputs['Object'], cement.inputs['Vector'])
    links.new(chips.outputs['Distance'], chip_mask.inputs['Value'])
    links.new(chips.outputs['Color'], chip_palette.inputs['Fac'])
    links.new(grit.outputs['Distance'], grit_mask.inputs['Value'])
    links.new(grit.outputs['Color'], grit_palette.inputs['Fac'])
    links.new(cement.outputs['Fac'], cement_ramp.inputs['Fac'])
    links.new(grit_mask.outputs['Result'], grit_mix.inputs['Factor'])
    links.new(cement_ramp.outputs['Color'], grit_mix.inputs['A'])
    links.new(grit_palette.outputs['Color'], grit_mix.inputs['B'])
    links.new(chip_mask.outputs['Result'], chip_mix.inputs['Factor'])
    links.new(grit_mix.outputs['Result'], chip_mix.inputs['A'])
    links.new(chip_palette.outputs['Color'], chip_mix.inputs['B'])
    links.new(chip_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(chip_mask.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp.inputs['Scale'].default_value = 20.0
    warp.inputs['Detail'].default_value = 2.0
    warp_mix.inputs['Factor'].default_value = 0.02
    chips.inputs['Scale'].default_value = 14.0
    chips.inputs['Randomness'].default_value = 1.0
    chip_mask.inputs['From Min'].default_value = 0.4
    chip_mask.inputs['From Max'].default_value = 0.38
    chip_palette.color_ramp.elements[0].position = 0.0
    chip_palette.color_ramp.elements[0].color = [0.02, 0.02, 0.02, 1.0]
    chip_palette.color_ramp.elements[1].position = 0.8
    chip_palette.color_ramp.elements[1].color = [0.5, 0.12, 0.06, 1.0]
    stop = chip_palette.color_ramp.elements.new(0.25)
    stop.color = [0.5, 0.48, 0.44, 1.0]
    stop = chip_palette.color_ramp.elements.new(0.5)
    stop.color = [0.25, 0.22, 0.2, 1.0]
    stop = chip_palette.color_ramp.elements.new(0.65)
    stop.color = [0.08, 0.15, 0.3, 1.0]
    grit.inputs['Scale'].default_value = 45.0
    grit.inputs['Randomness'].default_value = 1.0
    grit_mask.inputs['From Min'].default_value = 0.3
    grit_mask.inputs['From Max'].default_value = 0.28
    grit_palette.color_ramp.elements[0].position = 0.0
    grit_palette.color_ramp.elements[0].color = [0.1, 0.1, 0.1, 1.0]
    grit_palette.color_ramp.elements[1].position = 0.6
    grit_palette.color_ramp.elements[1].color = [0.35, 0.3, 0.26, 1.0]
    stop = grit_palette.color_ramp.elements.new(0.3)
    stop.color = [0.45, 0.2, 0.1, 1.0]
    cement.inputs['Scale'].default_value = 5.0
    cement.inputs['Detail'].default_value = 6.0
    cement_ramp.color_ramp.elements[0].position = 0.3
    cement_ramp.color_ramp.elements[0].color = [0.56, 0.55, 0.52, 1.0]
    cement_ramp.color_ramp.elements[1].position = 0.7
    cement_ramp.color_ramp.elements[1].color = [0.7, 0.69, 0.66, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.22
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.05
    bump.inputs['Distance'].default_value = 0.001

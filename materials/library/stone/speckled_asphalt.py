# matfarm: dialect=named blender=5.0
# family: stone
# name: Speckled Asphalt
# tags: stone, asphalt, road, tarmac, grey, aggregate, speckled, rough, street, pavement
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stones = nodes.new('ShaderNodeTexVoronoi')
    stone_colour = nodes.new('ShaderNodeTexVoronoi')
    chip_mask = nodes.new('ShaderNodeMapRange')
    chip_ramp = nodes.new('ShaderNodeValToRGB')
    binder = nodes.new('ShaderNodeTexNoise')
    binder_ramp = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    wear = nodes.new('ShaderNodeTexNoise')
    wear_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    stones.feature = 'F1'
    stone_colour.feature = 'F1'
    surface.data_type = 'RGBA'
    wear_mix.data_type = 'RGBA'
    wear_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], stones.inputs['Vector'])
    links.new(coords.outputs['Object'], stone_colour.inputs['Vector'])
    links.new(stones.outputs['Distance'], chip_mask.inputs['Value'])
    links.new(stone_colour.outputs['Color'], chip_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], binder.inputs['Vector'])
    links.new(binder.outputs['Fac'], binder_ramp.inputs['Fac'])
    links.new(chip_mask.outputs['Result'], surface.inputs['Factor'])
    links.new(binder_ramp.outputs['Color'], surface.inputs['A'])
    links.new(chip_ramp.outputs['Color'], surface.inputs['B'])
    links.new(coords.outputs['Object'], wear.inputs['Vector'])
    links.new(surface.outputs['Result'], wear_mix.inputs['A'])
    links.new(wear.outputs['Color'], wear_mix.inputs['B'])
    links.new(wear_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(chip_mask.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stones.inputs['Scale'].default_value = 120.0
    stone_colour.inputs['Scale'].default_value = 120.0
    chip_mask.inputs['From Min'].default_value = 0.42
    chip_mask.inputs['From Max'].default_value = 0.3
    chip_ramp.color_ramp.elements[0].position = 0.0
    chip_ramp.color_ramp.elements[0].color = [0.06, 0.06, 0.06, 1.0]
    chip_ramp.color_ramp.elements[1].position = 1.0
    chip_ramp.color_ramp.elements[1].color = [0.3, 0.29, 0.27, 1.0]
    stop = chip_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.15, 0.145, 0.14, 1.0]
    binder.inputs['Scale'].default_value = 200.0
    binder.inputs['Detail'].default_value = 2.0
    binder_ramp.color_ramp.elements[0].position = 0.35
    binder_ramp.color_ramp.elements[0].color = [0.02, 0.02, 0.021, 1.0]
    binder_ramp.color_ramp.elements[1].position = 0.7
    binder_ramp.color_ramp.elements[1].color = [0.05, 0.05, 0.052, 1.0]
    wear.inputs['Scale'].default_value = 2.0
    wear.inputs['Detail'].default_value = 5.0
    wear_mix.inputs['Factor'].default_value = 0.3
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.003

# matfarm: dialect=named blender=5.0
# family: metal
# name: Galvanised Zinc Spangle
# tags: metal, galvanised, zinc, spangle, crystals, silver grey, hot-dip, sheet, industrial
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    wobble = nodes.new('ShaderNodeTexNoise')
    warp = nodes.new('ShaderNodeMix')
    crystals = nodes.new('ShaderNodeTexVoronoi')
    borders = nodes.new('ShaderNodeTexVoronoi')
    shade_ramp = nodes.new('ShaderNodeValToRGB')
    border_ramp = nodes.new('ShaderNodeValToRGB')
    dendrite = nodes.new('ShaderNodeTexNoise')
    tex_mix = nodes.new('ShaderNodeMix')
    edge_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp.data_type = 'VECTOR'
    crystals.feature = 'F1'
    borders.feature = 'DISTANCE_TO_EDGE'
    tex_mix.data_type = 'RGBA'
    tex_mix.blend_type = 'OVERLAY'
    edge_mix.data_type = 'RGBA'
    edge_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], wobble.inputs['Vector'])
    links.new(coords.outputs['Object'], warp.inputs['A'])
    links.new(wobble.outputs['Color'], warp.inputs['B'])
    links.new(warp.outputs['Result'], crystals.inputs['Vector'])
    links.new(warp.outputs['Result'], borders.inputs['Vector'])
    links.new(crystals.outputs['Color'], shade_ramp.inputs['Fac'])
    links.new(borders.outputs['Distance'], border_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], dendrite.inputs['Vector'])
    links.new(shade_ramp.outputs['Color'], tex_mix.inputs['A'])
    links.new(dendrite.outputs['Color'], tex_mix.inputs['B'])
    links.new(tex_mix.outputs['Result'], edge_mix.inputs['A'])
    links.new(border_ramp.outputs['Color'], edge_mix.inputs['B'])
    links.new(edge_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(crystals.outputs['Color'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(dendrite.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    wobble.inputs['Scale'].default_value = 20.0
    wobble.inputs['Detail'].default_value = 3.0
    warp.inputs['Factor'].default_value = 0.03
    crystals.inputs['Scale'].default_value = 22.0
    borders.inputs['Scale'].default_value = 22.0
    shade_ramp.color_ramp.elements[0].position = 0.0
    shade_ramp.color_ramp.elements[0].color = [0.42, 0.43, 0.44, 1.0]
    shade_ramp.color_ramp.elements[1].position = 1.0
    shade_ramp.color_ramp.elements[1].color = [0.7, 0.71, 0.72, 1.0]
    border_ramp.color_ramp.elements[0].position = 0.0
    border_ramp.color_ramp.elements[0].color = [0.55, 0.55, 0.56, 1.0]
    border_ramp.color_ramp.elements[1].position = 0.04
    border_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    dendrite.inputs['Scale'].default_value = 90.0
    dendrite.inputs['Detail'].default_value = 4.0
    tex_mix.inputs['Factor'].default_value = 0.25
    edge_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.15
    rough.inputs['To Max'].default_value = 0.5
    bsdf.inputs['Metallic'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.15
    bump.inputs['Distance'].default_value = 0.0005

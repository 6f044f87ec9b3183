# matfarm: dialect=named blender=5.0
# family: metal
# name: Hammered Steel
# tags: metal, steel, hammered, planished, faceted, grey, silver, forged, handmade
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    big = nodes.new('ShaderNodeTexVoronoi')
    small = nodes.new('ShaderNodeTexVoronoi')
    big_sq = nodes.new('ShaderNodeMath')
    blend = nodes.new('ShaderNodeMath')
    scale_tone = nodes.new('ShaderNodeTexNoise')
    steel_ramp = nodes.new('ShaderNodeValToRGB')
    edge_tone = nodes.new('ShaderNodeMapRange')
    edge_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    big.feature = 'F1'
    small.feature = 'F1'
    big_sq.operation = 'POWER'
    blend.operation = 'MULTIPLY_ADD'
    edge_mix.data_type = 'RGBA'
    edge_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], big.inputs['Vector'])
    links.new(coords.outputs['Object'], small.inputs['Vector'])
    links.new(big.outputs['Distance'], big_sq.inputs['Value'])
    links.new(small.outputs['Distance'], blend.inputs['Value'])
    links.new(big_sq.outputs['Value'], blend.inputs['Value_002'])
    links.new(coords.outputs['Object'], scale_tone.inputs['Vector'])
    links.new(scale_tone.outputs['Fac'], steel_ramp.inputs['Fac'])
    links.new(big.outputs['Distance'], edge_tone.inputs['Value'])
    links.new(steel_ramp.outputs['Color'], edge_mix.inputs['A'])
    links.new(edge_tone.outputs['Result'], edge_mix.inputs['B'])
    links.new(edge_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(scale_tone.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(blend.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    big.inputs['Scale'].default_value = 14.0
    big.inputs['Randomness'].default_value = 0.8
    small.inputs['Scale'].default_value = 45.0
    small.inputs['Randomness'].default_value = 1.0
    big_sq.inputs['Value_001'].default_value = 2.0
    blend.inputs['Value_001'].default_value = 0.2
    scale_tone.inputs['Scale'].default_value = 2.5
    scale_tone.inputs['Detail'].default_value = 6.0
    steel_ramp.color_ramp.elements[0].position = 0.3
    steel_ramp.color_ramp.elements[0].color = [0.38, 0.39, 0.41, 1.0]
    steel_ramp.color_ramp.elements[1].position = 0.75
    steel_ramp.color_ramp.elements[1].color = [0.66, 0.67, 0.69, 1.0]
    edge_tone.inputs['From Min'].default_value = 0.2
    edge_tone.inputs['From Max'].default_value = 0.7
    edge_tone.inputs['To Min'].default_value = 1.0
    edge_tone.inputs['To Max'].default_value = 0.7
    edge_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.22
    rough.inputs['To Max'].default_value = 0.4
    bsdf.inputs['Metallic'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.02

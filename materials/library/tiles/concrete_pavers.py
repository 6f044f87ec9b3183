# matfarm: dialect=named blender=5.0
# family: tiles
# name: Grey Concrete Pavers
# tags: tiles, pavers, concrete, grey, rectangular, paving, driveway, sidewalk, chamfered, outdoor
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    pavers = nodes.new('ShaderNodeTexBrick')
    paver_ramp = nodes.new('ShaderNodeValToRGB')
    aggregate = nodes.new('ShaderNodeTexVoronoi')
    agg_ramp = nodes.new('ShaderNodeValToRGB')
    agg_mix = nodes.new('ShaderNodeMix')
    stains = nodes.new('ShaderNodeTexNoise')
    stain_mix = nodes.new('ShaderNodeMix')
    chamfer = nodes.new('ShaderNodeMapRange')
    joint_mix = nodes.new('ShaderNodeMix')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    pavers.offset = 0.5
    pavers.offset_frequency = 2
    aggregate.feature = 'F1'
    agg_mix.data_type = 'RGBA'
    agg_mix.blend_type = 'MULTIPLY'
    stain_mix.data_type = 'RGBA'
    stain_mix.blend_type = 'OVERLAY'
    joint_mix.data_type = 'RGBA'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], pavers.inputs['Vector'])
    links.new(pavers.outputs['Color'], paver_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], aggregate.inputs['Vector'])
    links.new(aggregate.outputs['Distance'], agg_ramp.inputs['Fac'])
    links.new(paver_ramp.outputs['Color'], agg_mix.inputs['A'])
    links.new(agg_ramp.outputs['Color'], agg_mix.inputs['B'])
    links.new(coords.outputs['Object'], stains.inputs['Vector'])
    links.new(agg_mix.outputs['Result'], stain_mix.inputs['A'])
    links.new(stains.outputs['Color'], stain_mix.inputs['B'])
    links.new(pavers.outputs['Fac'], chamfer.inputs['Value'])
    links.new(chamfer.outputs['Result'], joint_mix.inputs['Factor'])
    links.new(stain_mix.outputs['Result'], joint_mix.inputs['A'])
    links.new(joint_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(aggregate.outputs['Distance'], height.inputs['Value'])
    links.new(pavers.outputs['Fac'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    pavers.inputs['Scale'].default_value = 1.0
    pavers.inputs['Brick Width'].default_value = 0.2
    pavers.inputs['Row Height'].default_value = 0.1
    pavers.inputs['Mortar Size'].default_value = 0.006
    pavers.inputs['Mortar Smooth'].default_value = 0.8
    pavers.inputs['Bias'].default_value = 0.0
    pavers.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    pavers.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    pavers.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    paver_ramp.color_ramp.elements[0].position = 0.0
    paver_ramp.color_ramp.elements[0].color = [0.11, 0.11, 0.105, 1.0]
    paver_ramp.color_ramp.elements[1].position = 1.0
    paver_ramp.color_ramp.elements[1].color = [0.19, 0.185, 0.175, 1.0]
    aggregate.inputs['Scale'].default_value = 200.0
    agg_ramp.color_ramp.elements[0].position = 0.0
    agg_ramp.color_ramp.elements[0].color = [0.7, 0.7, 0.7, 1.0]
    agg_ramp.color_ramp.elements[1].position = 0.3
    agg_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    agg_mix.inputs['Factor'].default_value = 1.0
    stains.inputs['Scale'].default_value = 3.0
    stains.inputs['Detail'].default_value = 6.0
    stain_mix.inputs['Factor'].default_value = 0.3
    chamfer.inputs['From Min'].default_value = 0.3
    chamfer.inputs['From Max'].default_value = 1.0
    joint_mix.inputs['B'].default_value = [0.05, 0.048, 0.045, 1.0]
    height.inputs['Value_001'].default_value = 0.1
    bsdf.inputs['Roughness'].default_value = 0.88
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.9
    bump.inputs['Distance'].default_value = -0.008

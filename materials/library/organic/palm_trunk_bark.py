# matfarm: dialect=named blender=5.0
# family: organic
# name: Palm Trunk Bark
# tags: organic, bark, palm, trunk, leaf bases, diamond, fibrous, brown
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    diamond_turn = nodes.new('ShaderNodeMapping')
    leaf_bases = nodes.new('ShaderNodeTexBrick')
    fibre_map = nodes.new('ShaderNodeMapping')
    fibres = nodes.new('ShaderNodeTexNoise')
    shade = nodes.new('ShaderNodeTexNoise')
    base_ramp = nodes.new('ShaderNodeValToRGB')
    base_tint = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    gap_mix = nodes.new('ShaderNodeMix')
    fibre_mix = nodes.new('ShaderNodeMix')
    plate = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    leaf_bases.offset = 0.5
    leaf_bases.offset_frequency = 2
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    gap_mix.data_type = 'RGBA'
    fibre_mix.data_type = 'RGBA'
    fibre_mix.blend_type = 'OVERLAY'
    plate.operation = 'SUBTRACT'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], diamond_turn.inputs['Vector'])
    links.new(diamond_turn.outputs['Vector'], leaf_bases.inputs['Vector'])
    links.new(coords.outputs['Object'], fibre_map.inputs['Vector'])
    links.new(fibre_map.outputs['Vector'], fibres.inputs['Vector'])
    links.new(coords.outputs['Object'], shade.inputs['Vector'])
    links.new(shade.outputs['Fac'], base_ramp.inputs['Fac'])
    links.new(leaf_bases.outputs['Color'], base_tint.inputs['Fac'])
    links.new(base_ramp.outputs['Color'], tint_mix.inputs['A'])
    links.new(base_tint.outputs['Color'], tint_mix.inputs['B'])
    links.new(leaf_bases.outputs['Fac'], gap_mix.inputs['Factor'])
    links.new(tint_mix.outputs['Result'], gap_mix.inputs['A'])
    links.new(gap_mix.outputs['Result'], fibre_mix.inputs['A'])
    links.new(fibres.outputs['Color'], fibre_mix.inputs['B'])
    links.new(leaf_bases.outputs['Fac'], plate.inputs['Value_001'])
    links.new(fibres.outputs['Fac'], height.inputs['Value'])
    links.new(plate.outputs['Value'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(fibre_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    diamond_turn.inputs['Rotation'].default_value = [0.0, 0.0, 0.7854]
    leaf_bases.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    leaf_bases.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    leaf_bases.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    leaf_bases.inputs['Scale'].default_value = 1.0
    leaf_bases.inputs['Mortar Size'].default_value = 0.02
    leaf_bases.inputs['Mortar Smooth'].default_value = 0.6
    leaf_bases.inputs['Bias'].default_value = 0.0
    leaf_bases.inputs['Brick Width'].default_value = 0.16
    leaf_bases.inputs['Row Height'].default_value = 0.16
    fibre_map.inputs['Scale'].default_value = [90.0, 4.0, 1.0]
    fibres.inputs['Scale'].default_value = 1.0
    fibres.inputs['Detail'].default_value = 4.0
    fibres.inputs['Roughness'].default_value = 0.5
    shade.inputs['Scale'].default_value = 5.0
    shade.inputs['Detail'].default_value = 3.0
    shade.inputs['Roughness'].default_value = 0.5
    base_ramp.color_ramp.elements[0].position = 0.3
    base_ramp.color_ramp.elements[0].color = [0.112, 0.061, 0.032, 1.0]
    base_ramp.color_ramp.elements[1].position = 0.7
    base_ramp.color_ramp.elements[1].color = [0.254, 0.15, 0.072, 1.0]
    base_tint.color_ramp.elements[0].position = 0.0
    base_tint.color_ramp.elements[0].color = [0.521, 0.445, 0.352, 1.0]
    base_tint.color_ramp.elements[1].position = 1.0
    base_tint.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    gap_mix.inputs['B'].default_value = [0.023, 0.013, 0.007, 1.0]
    fibre_mix.inputs['Factor'].default_value = 0.2
    plate.inputs['Value'].default_value = 1.0
    height.inputs['Value_001'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.9
    bump.inputs['Distance'].default_value = 0.01
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3

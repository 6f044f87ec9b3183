# matfarm: dialect=named blender=5.0
# family: wood
# name: Natural Bamboo Flooring
# tags: wood, bamboo, flooring, strips, nodes, natural, blond, satin
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    strips = nodes.new('ShaderNodeTexBrick')
    node_shift = nodes.new('ShaderNodeVectorMath')
    node_rows = nodes.new('ShaderNodeTexWave')
    knuckle = nodes.new('ShaderNodeMapRange')
    fibre_map = nodes.new('ShaderNodeMapping')
    fibres = nodes.new('ShaderNodeTexNoise')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    strip_tint = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    knuckle_mix = nodes.new('ShaderNodeMix')
    seam_mix = nodes.new('ShaderNodeMix')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    strips.offset = 0.37
    strips.offset_frequency = 1
    node_shift.operation = 'MULTIPLY_ADD'
    node_rows.wave_type = 'BANDS'
    node_rows.wave_profile = 'SAW'
    node_rows.bands_direction = 'X'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    knuckle_mix.data_type = 'RGBA'
    seam_mix.data_type = 'RGBA'
    relief.operation = 'ADD'

    links.new(coords.outputs['Object'], strips.inputs['Vector'])
    links.new(strips.outputs['Color'], node_shift.inputs['Vector'])
    links.new(coords.outputs['Object'], node_shift.inputs['Vector_002'])
    links.new(node_shift.outputs['Vector'], node_rows.inputs['Vector'])
    links.new(node_rows.outputs['Fac'], knuckle.inputs['Value'])
    links.new(node_shift.outputs['Vector'], fibre_map.inputs['Vector'])
    links.new(fibre_map.outputs['Vector'], fibres.inputs['Vector'])
    links.new(fibres.outputs['Fac'], wood_ramp.inputs['Fac'])
    links.new(strips.outputs['Color'], strip_tint.inputs['Fac'])
    links.new(wood_ramp.outputs['Color'], tint_mix.inputs['A'])
    links.new(strip_tint.outputs['Color'], tint_mix.inputs['B'])
    links.new(knuckle.outputs['Result'], knuckle_mix.inputs['Factor'])
    links.new(tint_mix.outputs['Result'], knuckle_mix.inputs['A'])
    links.new(strips.outputs['Fac'], seam_mix.inputs['Factor'])
    links.new(knuckle_mix.outputs['Result'], seam_mix.inputs['A'])
    links.new(knuckle.outputs['Result'], relief.inputs['Value'])
    links.new(strips.outputs['Fac'], relief.inputs['Value_001'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(seam_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    strips.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    strips.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    strips.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    strips.inputs['Scale'].default_value = 1.0
    strips.inputs['Mortar Size'].default_value = 0.0008
    strips.inputs['Mortar Smooth'].default_value = 0.0
    strips.inputs['Bias'].default_value = 0.0
    strips.inputs['Brick Width'].default_value = 0.9
    strips.inputs['Row Height'].default_value = 0.022
    node_shift.inputs['Vector_001'].default_value = [0.41, 0.0, 0.0]
    node_rows.inputs['Scale'].default_value = 0.9
    node_rows.inputs['Distortion'].default_value = 0.0
    node_rows.inputs['Detail'].default_value = 0.0
    node_rows.inputs['Detail Scale'].default_value = 1.0
    node_rows.inputs['Detail Roughness'].default_value = 0.5
    knuckle.inputs['From Min'].default_value = 0.0
    knuckle.inputs['From Max'].default_value = 0.045
    knuckle.inputs['To Min'].default_value = 1.0
    knuckle.inputs['To Max'].default_value = 0.0
    fibre_map.inputs['Scale'].default_value = [2.0, 120.0, 1.0]
    fibres.inputs['Scale'].default_value = 1.0
    fibres.inputs['Detail'].default_value = 3.0
    fibres.inputs['Roughness'].default_value = 0.5
    wood_ramp.color_ramp.elements[0].position = 0.3
    wood_ramp.color_ramp.elements[0].color = [0.515, 0.296, 0.117, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.7
    wood_ramp.color_ramp.elements[1].color = [0.687, 0.451, 0.198, 1.0]
    strip_tint.color_ramp.elements[0].position = 0.0
    strip_tint.color_ramp.elements[0].color = [0.658, 0.546, 0.371, 1.0]
    strip_tint.color_ramp.elements[1].position = 1.0
    strip_tint.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    knuckle_mix.inputs['B'].default_value = [0.195, 0.091, 0.03, 1.0]
    seam_mix.inputs['B'].default_value = [0.102, 0.051, 0.018, 1.0]
    bump.inputs['Strength'].default_value = -0.3
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.35
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

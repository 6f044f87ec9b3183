# matfarm: dialect=named blender=5.0
# family: leather
# name: Ostrich-Embossed Chestnut Leather
# tags: leather, ostrich, embossed, quill, chestnut, brown, exotic, satin
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    quills = nodes.new('ShaderNodeTexVoronoi')
    quill_dome = nodes.new('ShaderNodeMapRange')
    quill_tip = nodes.new('ShaderNodeMapRange')
    grain = nodes.new('ShaderNodeTexVoronoi')
    fine = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    tip_dark = nodes.new('ShaderNodeMath')
    tip_mix = nodes.new('ShaderNodeMix')
    dome_light = nodes.new('ShaderNodeMath')
    dome_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    grain.feature = 'SMOOTH_F1'
    fine.operation = 'MULTIPLY'
    height.operation = 'MULTIPLY_ADD'
    tip_dark.operation = 'MULTIPLY'
    tip_mix.data_type = 'RGBA'
    dome_light.operation = 'MULTIPLY'
    dome_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], quills.inputs['Vector'])
    links.new(quills.outputs['Distance'], quill_dome.inputs['Value'])
    links.new(quills.outputs['Distance'], quill_tip.inputs['Value'])
    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(grain.outputs['Distance'], fine.inputs['Value'])
    links.new(quill_dome.outputs['Result'], height.inputs['Value'])
    links.new(fine.outputs['Value'], height.inputs['Value_002'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(quill_tip.outputs['Result'], tip_dark.inputs['Value'])
    links.new(tip_dark.outputs['Value'], tip_mix.inputs['Factor'])
    links.new(hide_ramp.outputs['Color'], tip_mix.inputs['A'])
    links.new(quill_dome.outputs['Result'], dome_light.inputs['Value'])
    links.new(dome_light.outputs['Value'], dome_mix.inputs['Factor'])
    links.new(tip_mix.outputs['Result'], dome_mix.inputs['A'])
    links.new(quill_dome.outputs['Result'], rough.inputs['Value'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(dome_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    quills.inputs['Scale'].default_value = 11.0
    quills.inputs['Randomness'].default_value = 0.8
    quill_dome.inputs['From Min'].default_value = 0.1
    quill_dome.inputs['From Max'].default_value = 0.3
    quill_dome.inputs['To Min'].default_value = 1.0
    quill_dome.inputs['To Max'].default_value = 0.0
    quill_tip.inputs['From Min'].default_value = 0.0
    quill_tip.inputs['From Max'].default_value = 0.06
    quill_tip.inputs['To Min'].default_value = 1.0
    quill_tip.inputs['To Max'].default_value = 0.0
    grain.inputs['Scale'].default_value = 180.0
    grain.inputs['Randomness'].default_value = 1.0
    grain.inputs['Smoothness'].default_value = 0.4
    fine.inputs['Value_001'].default_value = -0.25
    height.inputs['Value_001'].default_value = 1.0
    tone.inputs['Scale'].default_value = 4.0
    tone.inputs['Detail'].default_value = 4.0
    tone.inputs['Roughness'].default_value = 0.5
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.076, 0.02, 0.007, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.7
    hide_ramp.color_ramp.elements[1].color = [0.147, 0.038, 0.012, 1.0]
    tip_dark.inputs['Value_001'].default_value = 0.8
    tip_mix.inputs['B'].default_value = [0.027, 0.008, 0.003, 1.0]
    dome_light.inputs['Value_001'].default_value = 0.35
    dome_mix.inputs['B'].default_value = [0.231, 0.08, 0.027, 1.0]
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.5
    rough.inputs['To Max'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.004
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

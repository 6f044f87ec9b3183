# matfarm: dialect=named blender=5.0
# family: leather
# name: Worn Dark Brown Leather
# tags: leather, dark brown, worn, cracked, aged, vintage, crackle, armchair
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    drift = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    cracks = nodes.new('ShaderNodeTexVoronoi')
    crack_line = nodes.new('ShaderNodeMapRange')
    rub = nodes.new('ShaderNodeTexNoise')
    rubbed = nodes.new('ShaderNodeMapRange')
    light = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    worn_mix = nodes.new('ShaderNodeMix')
    height = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'RGBA'
    warp_mix.blend_type = 'LINEAR_LIGHT'
    cracks.feature = 'DISTANCE_TO_EDGE'
    light.operation = 'MAXIMUM'
    worn_mix.data_type = 'RGBA'
    height.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], drift.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(drift.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], cracks.inputs['Vector'])
    links.new(cracks.outputs['Distance'], crack_line.inputs['Value'])
    links.new(coords.outputs['Object'], rub.inputs['Vector'])
    links.new(rub.outputs['Fac'], rubbed.inputs['Value'])
    links.new(crack_line.outputs['Result'], light.inputs['Value'])
    links.new(rubbed.outputs['Result'], light.inputs['Value_001'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(light.outputs['Value'], worn_mix.inputs['Factor'])
    links.new(hide_ramp.outputs['Color'], worn_mix.inputs['A'])
    links.new(crack_line.outputs['Result'], height.inputs['Value_001'])
    links.new(rubbed.outputs['Result'], rough.inputs['Value'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(worn_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    drift.inputs['Scale'].default_value = 6.0
    drift.inputs['Detail'].default_value = 3.0
    drift.inputs['Roughness'].default_value = 0.5
    warp_mix.inputs['Factor'].default_value = 0.05
    cracks.inputs['Scale'].default_value = 28.0
    cracks.inputs['Randomness'].default_value = 1.0
    crack_line.inputs['From Min'].default_value = 0.0
    crack_line.inputs['From Max'].default_value = 0.05
    crack_line.inputs['To Min'].default_value = 1.0
    crack_line.inputs['To Max'].default_value = 0.0
    rub.inputs['Scale'].default_value = 2.5
    rub.inputs['Detail'].default_value = 6.0
    rub.inputs['Roughness'].default_value = 0.5
    rubbed.inputs['From Min'].default_value = 0.6
    rubbed.inputs['From Max'].default_value = 0.8
    rubbed.inputs['To Min'].default_value = 0.0
    rubbed.inputs['To Max'].default_value = 0.5
    tone.inputs['Scale'].default_value = 12.0
    tone.inputs['Detail'].default_value = 4.0
    tone.inputs['Roughness'].default_value = 0.5
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.018, 0.007, 0.003, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.7
    hide_ramp.color_ramp.elements[1].color = [0.037, 0.014, 0.007, 1.0]
    worn_mix.inputs['B'].default_value = [0.147, 0.061, 0.03, 1.0]
    height.inputs['Value'].default_value = 1.0
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 0.7
    rough.inputs['To Min'].default_value = 0.45
    rough.inputs['To Max'].default_value = 0.7
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

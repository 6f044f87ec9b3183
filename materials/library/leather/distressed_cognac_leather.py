# matfarm: dialect=named blender=5.0
# family: leather
# name: Distressed Cognac Leather
# tags: leather, cognac, brown, distressed, worn, pull-up, vintage, scuffed
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    tone = nodes.new('ShaderNodeTexNoise')
    hide_ramp = nodes.new('ShaderNodeValToRGB')
    wear = nodes.new('ShaderNodeTexNoise')
    wear_mask = nodes.new('ShaderNodeMapRange')
    scratches = nodes.new('ShaderNodeTexWave')
    scratch_mask = nodes.new('ShaderNodeMapRange')
    light = nodes.new('ShaderNodeMath')
    wear_mix = nodes.new('ShaderNodeMix')
    grain = nodes.new('ShaderNodeTexNoise')
    gouge = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    scratches.wave_type = 'BANDS'
    scratches.wave_profile = 'SAW'
    scratches.bands_direction = 'DIAGONAL'
    light.operation = 'MAXIMUM'
    wear_mix.data_type = 'RGBA'
    gouge.operation = 'MULTIPLY'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], hide_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], wear.inputs['Vector'])
    links.new(wear.outputs['Fac'], wear_mask.inputs['Value'])
    links.new(coords.outputs['Object'], scratches.inputs['Vector'])
    links.new(scratches.outputs['Fac'], scratch_mask.inputs['Value'])
    links.new(wear_mask.outputs['Result'], light.inputs['Value'])
    links.new(scratch_mask.outputs['Result'], light.inputs['Value_001'])
    links.new(light.outputs['Value'], wear_mix.inputs['Factor'])
    links.new(hide_ramp.outputs['Color'], wear_mix.inputs['A'])
    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(scratch_mask.outputs['Result'], gouge.inputs['Value'])
    links.new(grain.outputs['Fac'], height.inputs['Value'])
    links.new(gouge.outputs['Value'], height.inputs['Value_002'])
    links.new(light.outputs['Value'], rough.inputs['Value'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(wear_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    tone.inputs['Scale'].default_value = 3.0
    tone.inputs['Detail'].default_value = 6.0
    tone.inputs['Roughness'].default_value = 0.6
    hide_ramp.color_ramp.elements[0].position = 0.3
    hide_ramp.color_ramp.elements[0].color = [0.144, 0.028, 0.006, 1.0]
    hide_ramp.color_ramp.elements[1].position = 0.7
    hide_ramp.color_ramp.elements[1].color = [0.296, 0.067, 0.012, 1.0]
    wear.inputs['Scale'].default_value = 5.0
    wear.inputs['Detail'].default_value = 8.0
    wear.inputs['Roughness'].default_value = 0.65
    wear_mask.inputs['From Min'].default_value = 0.55
    wear_mask.inputs['From Max'].default_value = 0.7
    wear_mask.inputs['To Min'].default_value = 0.0
    wear_mask.inputs['To Max'].default_value = 1.0
    scratches.inputs['Scale'].default_value = 6.0
    scratches.inputs['Distortion'].default_value = 14.0
    scratches.inputs['Detail'].default_value = 3.0
    scratches.inputs['Detail Scale'].default_value = 2.0
    scratches.inputs['Detail Roughness'].default_value = 0.5
    scratch_mask.inputs['From Min'].default_value = 0.93
    scratch_mask.inputs['From Max'].default_value = 0.99
    scratch_mask.inputs['To Min'].default_value = 0.0
    scratch_mask.inputs['To Max'].default_value = 0.8
    wear_mix.inputs['B'].default_value = [0.527, 0.188, 0.047, 1.0]
    grain.inputs['Scale'].default_value = 220.0
    grain.inputs['Detail'].default_value = 2.0
    grain.inputs['Roughness'].default_value = 0.5
    gouge.inputs['Value_001'].default_value = -0.5
    height.inputs['Value_001'].default_value = 0.3
    rough.inputs['From Min'].default_value = 0.0
    rough.inputs['From Max'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.42
    rough.inputs['To Max'].default_value = 0.7
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

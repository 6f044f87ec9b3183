# matfarm: dialect=named blender=5.0
# family: fabric
# name: Faded Denim
# tags: fabric, denim, twill, indigo, blue, cotton, jeans, faded
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    twill = nodes.new('ShaderNodeTexWave')
    slub_map = nodes.new('ShaderNodeMapping')
    slub = nodes.new('ShaderNodeTexNoise')
    fade = nodes.new('ShaderNodeTexNoise')
    weave = nodes.new('ShaderNodeMath')
    indigo_ramp = nodes.new('ShaderNodeValToRGB')
    fade_ramp = nodes.new('ShaderNodeValToRGB')
    fade_mix = nodes.new('ShaderNodeMix')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    weave.operation = 'MULTIPLY_ADD'
    fade_mix.data_type = 'RGBA'
    fade_mix.blend_type = 'SCREEN'
    height.operation = 'ADD'
    twill.wave_type = 'BANDS'
    twill.bands_direction = 'DIAGONAL'
    twill.wave_profile = 'SIN'

    links.new(coords.outputs['Object'], twill.inputs['Vector'])
    links.new(coords.outputs['Object'], slub_map.inputs['Vector'])
    links.new(slub_map.outputs['Vector'], slub.inputs['Vector'])
    links.new(coords.outputs['Object'], fade.inputs['Vector'])
    links.new(twill.outputs['Fac'], weave.inputs['Value'])
    links.new(slub.outputs['Fac'], weave.inputs['Value_002'])
    links.new(weave.outputs['Value'], indigo_ramp.inputs['Fac'])
    links.new(fade.outputs['Fac'], fade_ramp.inputs['Fac'])
    links.new(indigo_ramp.outputs['Color'], fade_mix.inputs['A'])
    links.new(fade_ramp.outputs['Color'], fade_mix.inputs['B'])
    links.new(fade_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(twill.outputs['Fac'], height.inputs['Value'])
    links.new(slub.outputs['Fac'], height.inputs['Value_001'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    twill.inputs['Scale'].default_value = 30.0
    twill.inputs['Distortion'].default_value = 0.3
    slub_map.inputs['Scale'].default_value = [120.0, 4.0, 1.0]
    slub.inputs['Scale'].default_value = 1.0
    slub.inputs['Detail'].default_value = 6.0
    fade.inputs['Scale'].default_value = 3.0
    fade.inputs['Detail'].default_value = 6.0
    weave.inputs['Value_001'].default_value = 0.4
    indigo_ramp.color_ramp.elements[0].position = 0.3
    indigo_ramp.color_ramp.elements[0].color = [0.012, 0.03, 0.09, 1.0]
    indigo_ramp.color_ramp.elements[1].position = 1.0
    indigo_ramp.color_ramp.elements[1].color = [0.1, 0.16, 0.3, 1.0]
    fade_ramp.color_ramp.elements[0].position = 0.45
    fade_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    fade_ramp.color_ramp.elements[1].position = 0.75
    fade_ramp.color_ramp.elements[1].color = [0.1, 0.12, 0.16, 1.0]
    fade_mix.inputs['Factor'].default_value = 1.0
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Sheen Weight'].default_value = 0.4
    bsdf.inputs['Specular IOR Level'].default_value = 0.25
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.002

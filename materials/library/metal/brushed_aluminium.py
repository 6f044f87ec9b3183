# matfarm: dialect=named blender=5.0
# family: metal
# name: Brushed Aluminium
# tags: metal, aluminium, brushed, silver, light grey, satin, anisotropic, sheet
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    streaks = nodes.new('ShaderNodeMapping')
    fine = nodes.new('ShaderNodeTexNoise')
    coarse = nodes.new('ShaderNodeTexWave')
    combine = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeValToRGB')
    patches = nodes.new('ShaderNodeTexNoise')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    combine.operation = 'MULTIPLY_ADD'
    coarse.wave_type = 'BANDS'
    coarse.bands_direction = 'Y'
    coarse.wave_profile = 'SIN'

    links.new(coords.outputs['Object'], streaks.inputs['Vector'])
    links.new(streaks.outputs['Vector'], fine.inputs['Vector'])
    links.new(coords.outputs['Object'], coarse.inputs['Vector'])
    links.new(coarse.outputs['Fac'], combine.inputs['Value'])
    links.new(fine.outputs['Fac'], combine.inputs['Value_002'])
    links.new(combine.outputs['Value'], tone.inputs['Fac'])
    links.new(tone.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(coords.outputs['Object'], patches.inputs['Vector'])
    links.new(patches.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(fine.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    streaks.inputs['Scale'].default_value = [0.8, 220.0, 1.0]
    fine.inputs['Scale'].default_value = 6.0
    fine.inputs['Detail'].default_value = 12.0
    fine.inputs['Roughness'].default_value = 0.8
    coarse.inputs['Scale'].default_value = 9.0
    coarse.inputs['Distortion'].default_value = 6.0
    coarse.inputs['Detail'].default_value = 4.0
    combine.inputs['Value_001'].default_value = 0.12
    tone.color_ramp.elements[0].position = 0.4
    tone.color_ramp.elements[0].color = [0.42, 0.43, 0.45, 1.0]
    tone.color_ramp.elements[1].position = 0.75
    tone.color_ramp.elements[1].color = [0.72, 0.73, 0.75, 1.0]
    patches.inputs['Scale'].default_value = 1.5
    patches.inputs['Detail'].default_value = 4.0
    rough.inputs['To Min'].default_value = 0.26
    rough.inputs['To Max'].default_value = 0.34
    bsdf.inputs['Metallic'].default_value = 1.0
    bsdf.inputs['Anisotropic'].default_value = 0.8
    bsdf.inputs['Anisotropic Rotation'].default_value = 0.0
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.0005

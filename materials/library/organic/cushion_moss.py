# matfarm: dialect=named blender=5.0
# family: organic
# name: Cushion Moss
# tags: organic, moss, green, forest floor, soft, velvety, cushions, plant
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    cushions = nodes.new('ShaderNodeTexVoronoi')
    mound = nodes.new('ShaderNodeMath')
    fronds = nodes.new('ShaderNodeTexNoise')
    tips = nodes.new('ShaderNodeTexWhiteNoise')
    height = nodes.new('ShaderNodeMath')
    fuzz = nodes.new('ShaderNodeMath')
    moss_ramp = nodes.new('ShaderNodeValToRGB')
    patches = nodes.new('ShaderNodeTexNoise')
    patch_ramp = nodes.new('ShaderNodeValToRGB')
    patch_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    cushions.feature = 'SMOOTH_F1'
    mound.operation = 'SUBTRACT'
    height.operation = 'MULTIPLY_ADD'
    fuzz.operation = 'MULTIPLY_ADD'
    patch_mix.data_type = 'RGBA'
    patch_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], cushions.inputs['Vector'])
    links.new(coords.outputs['Object'], fronds.inputs['Vector'])
    links.new(coords.outputs['Object'], tips.inputs['Vector'])
    links.new(coords.outputs['Object'], patches.inputs['Vector'])
    links.new(cushions.outputs['Distance'], mound.inputs['Value_001'])
    links.new(fronds.outputs['Fac'], height.inputs['Value'])
    links.new(mound.outputs['Value'], height.inputs['Value_002'])
    links.new(tips.outputs['Value'], fuzz.inputs['Value'])
    links.new(height.outputs['Value'], fuzz.inputs['Value_002'])
    links.new(fuzz.outputs['Value'], moss_ramp.inputs['Fac'])
    links.new(patches.outputs['Fac'], patch_ramp.inputs['Fac'])
    links.new(moss_ramp.outputs['Color'], patch_mix.inputs['A'])
    links.new(patch_ramp.outputs['Color'], patch_mix.inputs['B'])
    links.new(patch_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(fuzz.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    cushions.inputs['Scale'].default_value = 6.0
    cushions.inputs['Smoothness'].default_value = 0.8
    mound.inputs['Value'].default_value = 1.0
    fronds.inputs['Scale'].default_value = 80.0
    fronds.inputs['Detail'].default_value = 8.0
    fronds.inputs['Roughness'].default_value = 0.75
    height.inputs['Value_001'].default_value = 0.5
    fuzz.inputs['Value_001'].default_value = 0.15
    moss_ramp.color_ramp.elements[0].position = 0.45
    moss_ramp.color_ramp.elements[0].color = [0.01, 0.02, 0.004, 1.0]
    moss_ramp.color_ramp.elements[1].position = 1.0
    moss_ramp.color_ramp.elements[1].color = [0.2, 0.3, 0.03, 1.0]
    stop = moss_ramp.color_ramp.elements.new(0.8)
    stop.color = [0.06, 0.14, 0.015, 1.0]
    patches.inputs['Scale'].default_value = 2.0
    patches.inputs['Detail'].default_value = 5.0
    patch_ramp.color_ramp.elements[0].position = 0.35
    patch_ramp.color_ramp.elements[0].color = [1.0, 0.85, 0.55, 1.0]
    patch_ramp.color_ramp.elements[1].position = 0.65
    patch_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    patch_mix.inputs['Factor'].default_value = 1.0
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Sheen Weight'].default_value = 0.6
    bsdf.inputs['Sheen Roughness'].default_value = 0.5
    bsdf.inputs['Sheen Tint'].default_value = [0.7, 0.9, 0.4, 1.0]
    bsdf.inputs['Specular IOR Level'].default_value = 0.25
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.02

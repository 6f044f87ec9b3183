# matfarm: dialect=named blender=5.0
# family: ground
# name: Dry Yellow Grass
# tags: ground, grass, dry, straw, yellow, beige, dead grass, summer, field, meadow
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    wind = nodes.new('ShaderNodeTexNoise')
    bend = nodes.new('ShaderNodeMix')
    strands = nodes.new('ShaderNodeMapping')
    thatch = nodes.new('ShaderNodeTexWave')
    cross = nodes.new('ShaderNodeMapping')
    thatch_b = nodes.new('ShaderNodeTexWave')
    layers = nodes.new('ShaderNodeMath')
    straw_ramp = nodes.new('ShaderNodeValToRGB')
    green = nodes.new('ShaderNodeTexNoise')
    green_ramp = nodes.new('ShaderNodeValToRGB')
    green_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    bend.data_type = 'VECTOR'
    strands.vector_type = 'TEXTURE'
    thatch.wave_type = 'BANDS'
    thatch.bands_direction = 'X'
    thatch.wave_profile = 'SAW'
    cross.vector_type = 'TEXTURE'
    thatch_b.wave_type = 'BANDS'
    thatch_b.bands_direction = 'X'
    thatch_b.wave_profile = 'SAW'
    layers.operation = 'MAXIMUM'
    green_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], wind.inputs['Vector'])
    links.new(coords.outputs['Object'], bend.inputs['A'])
    links.new(wind.outputs['Color'], bend.inputs['B'])
    links.new(bend.outputs['Result'], strands.inputs['Vector'])
    links.new(bend.outputs['Result'], cross.inputs['Vector'])
    links.new(strands.outputs['Vector'], thatch.inputs['Vector'])
    links.new(cross.outputs['Vector'], thatch_b.inputs['Vector'])
    links.new(thatch.outputs['Fac'], layers.inputs['Value'])
    links.new(thatch_b.outputs['Fac'], layers.inputs['Value_001'])
    links.new(layers.outputs['Value'], straw_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], green.inputs['Vector'])
    links.new(green.outputs['Fac'], green_ramp.inputs['Fac'])
    links.new(green_ramp.outputs['Alpha'], green_mix.inputs['Factor'])
    links.new(straw_ramp.outputs['Color'], green_mix.inputs['A'])
    links.new(green_ramp.outputs['Color'], green_mix.inputs['B'])
    links.new(green_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(layers.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    wind.inputs['Scale'].default_value = 3.0
    wind.inputs['Detail'].default_value = 3.0
    bend.inputs['Factor'].default_value = 0.12
    strands.inputs['Rotation'].default_value = [0.0, 0.0, 0.6]
    strands.inputs['Scale'].default_value = [0.2, 1.0, 1.0]
    thatch.inputs['Scale'].default_value = 9.0
    thatch.inputs['Distortion'].default_value = 3.0
    thatch.inputs['Detail'].default_value = 4.0
    thatch.inputs['Detail Scale'].default_value = 3.0
    cross.inputs['Rotation'].default_value = [0.0, 0.0, 2.2]
    cross.inputs['Scale'].default_value = [0.25, 1.0, 1.0]
    thatch_b.inputs['Scale'].default_value = 8.0
    thatch_b.inputs['Distortion'].default_value = 3.5
    thatch_b.inputs['Detail'].default_value = 4.0
    thatch_b.inputs['Detail Scale'].default_value = 3.0
    straw_ramp.color_ramp.elements[0].position = 0.45
    straw_ramp.color_ramp.elements[0].color = [0.03, 0.022, 0.01, 1.0]
    straw_ramp.color_ramp.elements[1].position = 0.95
    straw_ramp.color_ramp.elements[1].color = [0.58, 0.45, 0.2, 1.0]
    stop = straw_ramp.color_ramp.elements.new(0.75)
    stop.color = [0.3, 0.2, 0.08, 1.0]
    green.inputs['Scale'].default_value = 4.0
    green.inputs['Detail'].default_value = 4.0
    green_ramp.color_ramp.elements[0].position = 0.6
    green_ramp.color_ramp.elements[0].color = [0.1, 0.12, 0.03, 0.0]
    green_ramp.color_ramp.elements[1].position = 0.8
    green_ramp.color_ramp.elements[1].color = [0.12, 0.15, 0.04, 0.6]
    bsdf.inputs['Roughness'].default_value = 0.75
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.7
    bump.inputs['Distance'].default_value = 0.01

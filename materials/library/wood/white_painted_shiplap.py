# matfarm: dialect=named blender=5.0
# family: wood
# name: White Painted Shiplap
# tags: wood, painted, white, shiplap, boards, wall, satin, cottage
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    planks = nodes.new('ShaderNodeTexBrick')
    scatter = nodes.new('ShaderNodeVectorMath')
    grain_stretch = nodes.new('ShaderNodeMapping')
    figure = nodes.new('ShaderNodeTexWave')
    brush_map = nodes.new('ShaderNodeMapping')
    brush = nodes.new('ShaderNodeTexNoise')
    paint_ramp = nodes.new('ShaderNodeValToRGB')
    gap_mix = nodes.new('ShaderNodeMix')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    planks.offset = 0.5
    planks.offset_frequency = 1
    scatter.operation = 'MULTIPLY_ADD'
    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SIN'
    figure.bands_direction = 'Y'
    gap_mix.data_type = 'RGBA'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], planks.inputs['Vector'])
    links.new(planks.outputs['Color'], scatter.inputs['Vector'])
    links.new(coords.outputs['Object'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], grain_stretch.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(coords.outputs['Object'], brush_map.inputs['Vector'])
    links.new(brush_map.outputs['Vector'], brush.inputs['Vector'])
    links.new(brush.outputs['Fac'], paint_ramp.inputs['Fac'])
    links.new(planks.outputs['Fac'], gap_mix.inputs['Factor'])
    links.new(paint_ramp.outputs['Color'], gap_mix.inputs['A'])
    links.new(planks.outputs['Fac'], face.inputs['Value_001'])
    links.new(figure.outputs['Fac'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(gap_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    planks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    planks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    planks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    planks.inputs['Scale'].default_value = 1.0
    planks.inputs['Mortar Size'].default_value = 0.004
    planks.inputs['Mortar Smooth'].default_value = 0.0
    planks.inputs['Bias'].default_value = 0.0
    planks.inputs['Brick Width'].default_value = 3.0
    planks.inputs['Row Height'].default_value = 0.15
    scatter.inputs['Vector_001'].default_value = [3.7, 9.1, 0.0]
    grain_stretch.inputs['Scale'].default_value = [0.1, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 8.0
    figure.inputs['Distortion'].default_value = 8.0
    figure.inputs['Detail'].default_value = 3.0
    figure.inputs['Detail Scale'].default_value = 1.0
    figure.inputs['Detail Roughness'].default_value = 0.5
    brush_map.inputs['Scale'].default_value = [0.05, 3.0, 1.0]
    brush.inputs['Scale'].default_value = 20.0
    brush.inputs['Detail'].default_value = 3.0
    brush.inputs['Roughness'].default_value = 0.5
    paint_ramp.color_ramp.elements[0].position = 0.3
    paint_ramp.color_ramp.elements[0].color = [0.73, 0.716, 0.672, 1.0]
    paint_ramp.color_ramp.elements[1].position = 0.7
    paint_ramp.color_ramp.elements[1].color = [0.863, 0.855, 0.823, 1.0]
    gap_mix.inputs['B'].default_value = [0.144, 0.133, 0.114, 1.0]
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.05
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.004
    bsdf.inputs['Roughness'].default_value = 0.45
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

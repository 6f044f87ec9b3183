# matfarm: dialect=named blender=5.0
# family: brick
# name: Stack Bond Roman Brick
# tags: brick, stack bond, stacked, roman brick, long, thin, brown, tan, modern, wall
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    bricks = nodes.new('ShaderNodeTexBrick')
    shift = nodes.new('ShaderNodeMix')
    clay = nodes.new('ShaderNodeTexWave')
    clay_ramp = nodes.new('ShaderNodeValToRGB')
    tone = nodes.new('ShaderNodeValToRGB')
    tone_mix = nodes.new('ShaderNodeMix')
    mortar_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    bricks.offset = 0.0
    bricks.offset_frequency = 1
    shift.data_type = 'VECTOR'
    clay.wave_type = 'BANDS'
    clay.bands_direction = 'X'
    tone_mix.data_type = 'RGBA'
    tone_mix.blend_type = 'MULTIPLY'
    mortar_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], bricks.inputs['Vector'])
    links.new(coords.outputs['Object'], shift.inputs['A'])
    links.new(bricks.outputs['Color'], shift.inputs['B'])
    links.new(shift.outputs['Result'], clay.inputs['Vector'])
    links.new(clay.outputs['Fac'], clay_ramp.inputs['Fac'])
    links.new(bricks.outputs['Color'], tone.inputs['Fac'])
    links.new(clay_ramp.outputs['Color'], tone_mix.inputs['A'])
    links.new(tone.outputs['Color'], tone_mix.inputs['B'])
    links.new(bricks.outputs['Fac'], mortar_mix.inputs['Factor'])
    links.new(tone_mix.outputs['Result'], mortar_mix.inputs['A'])
    links.new(mortar_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bricks.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bricks.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    bricks.inputs['Scale'].default_value = 1.0
    bricks.inputs['Brick Width'].default_value = 0.3
    bricks.inputs['Row Height'].default_value = 0.05
    bricks.inputs['Mortar Size'].default_value = 0.006
    bricks.inputs['Mortar Smooth'].default_value = 0.2
    bricks.inputs['Bias'].default_value = 0.0
    bricks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    bricks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    bricks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    shift.inputs['Factor'].default_value = 0.5
    clay.inputs['Scale'].default_value = 4.0
    clay.inputs['Distortion'].default_value = 3.0
    clay.inputs['Detail'].default_value = 4.0
    clay_ramp.color_ramp.elements[0].position = 0.2
    clay_ramp.color_ramp.elements[0].color = [0.2, 0.115, 0.06, 1.0]
    clay_ramp.color_ramp.elements[1].position = 0.8
    clay_ramp.color_ramp.elements[1].color = [0.27, 0.16, 0.085, 1.0]
    tone.color_ramp.elements[0].position = 0.0
    tone.color_ramp.elements[0].color = [0.55, 0.5, 0.45, 1.0]
    tone.color_ramp.elements[1].position = 1.0
    tone.color_ramp.elements[1].color = [1.0, 0.95, 0.88, 1.0]
    tone_mix.inputs['Factor'].default_value = 1.0
    mortar_mix.inputs['B'].default_value = [0.36, 0.34, 0.3, 1.0]
    rough.inputs['To Min'].default_value = 0.8
    rough.inputs['To Max'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = -0.006

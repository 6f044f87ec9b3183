# matfarm: dialect=named blender=5.0
# family: brick
# name: Dark Clinker Brick
# tags: brick, clinker, dark, purple, brown, glazed, wall, masonry
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    bricks = nodes.new('ShaderNodeTexBrick')
    tone = nodes.new('ShaderNodeTexNoise')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    burn = nodes.new('ShaderNodeTexNoise')
    burn_ramp = nodes.new('ShaderNodeValToRGB')
    burn_mix = nodes.new('ShaderNodeMix')
    sheen = nodes.new('ShaderNodeTexNoise')
    rough = nodes.new('ShaderNodeMapRange')
    rough_mortar = nodes.new('ShaderNodeMath')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    burn_mix.data_type = 'RGBA'
    burn_mix.blend_type = 'MULTIPLY'
    rough_mortar.operation = 'MAXIMUM'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'
    bricks.offset = 0.5
    bricks.offset_frequency = 2

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], bricks.inputs['Vector'])
    links.new(mapping.outputs['Vector'], tone.inputs['Vector'])
    links.new(mapping.outputs['Vector'], burn.inputs['Vector'])
    links.new(mapping.outputs['Vector'], sheen.inputs['Vector'])
    links.new(tone.outputs['Fac'], tone_ramp.inputs['Fac'])
    links.new(tone_ramp.outputs['Color'], bricks.inputs['Color1'])
    links.new(burn.outputs['Fac'], burn_ramp.inputs['Fac'])
    links.new(bricks.outputs['Color'], burn_mix.inputs['A'])
    links.new(burn_ramp.outputs['Color'], burn_mix.inputs['B'])
    links.new(burn_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(sheen.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], rough_mortar.inputs['Value'])
    links.new(bricks.outputs['Fac'], rough_mortar.inputs['Value_001'])
    links.new(rough_mortar.outputs['Value'], bsdf.inputs['Roughness'])
    links.new(bricks.outputs['Fac'], face.inputs['Value_001'])
    links.new(tone.outputs['Fac'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    bricks.inputs['Scale'].default_value = 1.0
    bricks.inputs['Brick Width'].default_value = 0.24
    bricks.inputs['Row Height'].default_value = 0.062
    bricks.inputs['Mortar Size'].default_value = 0.008
    bricks.inputs['Mortar Smooth'].default_value = 0.05
    bricks.inputs['Bias'].default_value = 0.0
    bricks.inputs['Color2'].default_value = [0.045, 0.025, 0.022, 1.0]
    bricks.inputs['Mortar'].default_value = [0.22, 0.21, 0.2, 1.0]
    tone.inputs['Scale'].default_value = 14.0
    tone.inputs['Detail'].default_value = 6.0
    tone.inputs['Roughness'].default_value = 0.65
    tone_ramp.color_ramp.elements[0].position = 0.35
    tone_ramp.color_ramp.elements[0].color = [0.07, 0.035, 0.04, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.7
    tone_ramp.color_ramp.elements[1].color = [0.2, 0.08, 0.05, 1.0]
    burn.inputs['Scale'].default_value = 4.0
    burn.inputs['Detail'].default_value = 4.0
    burn_ramp.color_ramp.elements[0].position = 0.4
    burn_ramp.color_ramp.elements[0].color = [0.45, 0.38, 0.42, 1.0]
    burn_ramp.color_ramp.elements[1].position = 0.65
    burn_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    burn_mix.inputs['Factor'].default_value = 1.0
    sheen.inputs['Scale'].default_value = 6.0
    sheen.inputs['Detail'].default_value = 3.0
    rough.inputs['From Min'].default_value = 0.35
    rough.inputs['From Max'].default_value = 0.65
    rough.inputs['To Min'].default_value = 0.55
    rough.inputs['To Max'].default_value = 0.85
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.15
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.7
    bump.inputs['Distance'].default_value = 0.008

# matfarm: dialect=named blender=5.0
# family: wood
# name: Oak-Look Laminate Flooring
# tags: wood, laminate, flooring, oak look, planks, beige, satin, printed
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
    pores = nodes.new('ShaderNodeTexNoise')
    grain = nodes.new('ShaderNodeMath')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    plank_tint = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    seam_mix = nodes.new('ShaderNodeMix')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    planks.offset = 0.33
    planks.offset_frequency = 3
    scatter.operation = 'MULTIPLY_ADD'
    figure.wave_type = 'BANDS'
    figure.wave_profile = 'SIN'
    figure.bands_direction = 'Y'
    grain.operation = 'MULTIPLY_ADD'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    seam_mix.data_type = 'RGBA'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], planks.inputs['Vector'])
    links.new(planks.outputs['Color'], scatter.inputs['Vector'])
    links.new(coords.outputs['Object'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], grain_stretch.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(grain_stretch.outputs['Vector'], pores.inputs['Vector'])
    links.new(pores.outputs['Fac'], grain.inputs['Value'])
    links.new(figure.outputs['Fac'], grain.inputs['Value_002'])
    links.new(grain.outputs['Value'], wood_ramp.inputs['Fac'])
    links.new(planks.outputs['Color'], plank_tint.inputs['Fac'])
    links.new(wood_ramp.outputs['Color'], tint_mix.inputs['A'])
    links.new(plank_tint.outputs['Color'], tint_mix.inputs['B'])
    links.new(planks.outputs['Fac'], seam_mix.inputs['Factor'])
    links.new(tint_mix.outputs['Result'], seam_mix.inputs['A'])
    links.new(planks.outputs['Fac'], face.inputs['Value_001'])
    links.new(grain.outputs['Value'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(seam_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    planks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    planks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    planks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    planks.inputs['Scale'].default_value = 1.0
    planks.inputs['Mortar Size'].default_value = 0.0015
    planks.inputs['Mortar Smooth'].default_value = 0.0
    planks.inputs['Bias'].default_value = 0.0
    planks.inputs['Brick Width'].default_value = 1.38
    planks.inputs['Row Height'].default_value = 0.19
    scatter.inputs['Vector_001'].default_value = [3.7, 9.1, 0.0]
    grain_stretch.inputs['Scale'].default_value = [0.1, 1.0, 1.0]
    figure.inputs['Scale'].default_value = 9.0
    figure.inputs['Distortion'].default_value = 8.0
    figure.inputs['Detail'].default_value = 3.0
    figure.inputs['Detail Scale'].default_value = 1.2
    figure.inputs['Detail Roughness'].default_value = 0.5
    pores.inputs['Scale'].default_value = 80.0
    pores.inputs['Detail'].default_value = 3.0
    pores.inputs['Roughness'].default_value = 0.5
    grain.inputs['Value_001'].default_value = 0.4
    wood_ramp.color_ramp.elements[0].position = 0.3
    wood_ramp.color_ramp.elements[0].color = [0.275, 0.178, 0.098, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.8
    wood_ramp.color_ramp.elements[1].color = [0.503, 0.376, 0.231, 1.0]
    plank_tint.color_ramp.elements[0].position = 0.0
    plank_tint.color_ramp.elements[0].color = [0.687, 0.644, 0.578, 1.0]
    plank_tint.color_ramp.elements[1].position = 1.0
    plank_tint.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    seam_mix.inputs['B'].default_value = [0.044, 0.031, 0.021, 1.0]
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.05
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.38
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

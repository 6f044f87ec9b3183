# matfarm: dialect=named blender=5.0
# family: concrete
# name: Beige Eggshell Wall Paint
# tags: paint, wall, beige, eggshell, smooth, interior, warm, roller
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stipple = nodes.new('ShaderNodeTexVoronoi')
    drift = nodes.new('ShaderNodeTexNoise')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    shade = nodes.new('ShaderNodeMapRange')
    pit = nodes.new('ShaderNodeMath')
    pit_mix = nodes.new('ShaderNodeMix')
    grit = nodes.new('ShaderNodeTexNoise')
    grit_mix = nodes.new('ShaderNodeMix')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    stipple.feature = 'SMOOTH_F1'
    pit.operation = 'SUBTRACT'
    pit_mix.data_type = 'RGBA'
    grit_mix.data_type = 'RGBA'
    grit_mix.blend_type = 'OVERLAY'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], stipple.inputs['Vector'])
    links.new(coords.outputs['Object'], drift.inputs['Vector'])
    links.new(drift.outputs['Fac'], tone_ramp.inputs['Fac'])
    links.new(stipple.outputs['Distance'], shade.inputs['Value'])
    links.new(shade.outputs['Result'], pit.inputs['Value_001'])
    links.new(pit.outputs['Value'], pit_mix.inputs['Factor'])
    links.new(tone_ramp.outputs['Color'], pit_mix.inputs['A'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(pit_mix.outputs['Result'], grit_mix.inputs['A'])
    links.new(grit.outputs['Color'], grit_mix.inputs['B'])
    links.new(grit.outputs['Fac'], relief.inputs['Value'])
    links.new(stipple.outputs['Distance'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(grit_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stipple.inputs['Scale'].default_value = 55.0
    stipple.inputs['Randomness'].default_value = 1.0
    stipple.inputs['Smoothness'].default_value = 0.5
    drift.inputs['Scale'].default_value = 2.0
    drift.inputs['Detail'].default_value = 3.0
    drift.inputs['Roughness'].default_value = 0.5
    tone_ramp.color_ramp.elements[0].position = 0.25
    tone_ramp.color_ramp.elements[0].color = [0.392, 0.301, 0.195, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.75
    tone_ramp.color_ramp.elements[1].color = [0.527, 0.423, 0.287, 1.0]
    shade.inputs['From Min'].default_value = 0.0
    shade.inputs['From Max'].default_value = 1.0
    shade.inputs['To Min'].default_value = 1.0
    shade.inputs['To Max'].default_value = 0.75
    pit.inputs['Value'].default_value = 1.0
    pit_mix.inputs['B'].default_value = [0.262, 0.202, 0.127, 1.0]
    grit.inputs['Scale'].default_value = 260.0
    grit.inputs['Detail'].default_value = 3.0
    grit.inputs['Roughness'].default_value = 0.6
    grit_mix.inputs['Factor'].default_value = 0.15
    relief.inputs['Value_001'].default_value = 0.3
    bump.inputs['Strength'].default_value = -0.5
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.55
    bsdf.inputs['Specular IOR Level'].default_value = 0.4

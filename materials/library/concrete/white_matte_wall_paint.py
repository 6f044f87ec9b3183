# matfarm: dialect=named blender=5.0
# family: concrete
# name: White Matte Wall Paint
# tags: paint, wall, white, matte, smooth, roller, interior, emulsion
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stipple = nodes.new('ShaderNodeTexNoise')
    roller_map = nodes.new('ShaderNodeMapping')
    roller = nodes.new('ShaderNodeTexNoise')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    stipple_mix = nodes.new('ShaderNodeMix')
    grit = nodes.new('ShaderNodeTexVoronoi')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    stipple_mix.data_type = 'RGBA'
    stipple_mix.blend_type = 'OVERLAY'
    grit.feature = 'SMOOTH_F1'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], stipple.inputs['Vector'])
    links.new(coords.outputs['Object'], roller_map.inputs['Vector'])
    links.new(roller_map.outputs['Vector'], roller.inputs['Vector'])
    links.new(roller.outputs['Fac'], tone_ramp.inputs['Fac'])
    links.new(tone_ramp.outputs['Color'], stipple_mix.inputs['A'])
    links.new(stipple.outputs['Color'], stipple_mix.inputs['B'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(grit.outputs['Distance'], relief.inputs['Value'])
    links.new(stipple.outputs['Fac'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(stipple_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stipple.inputs['Scale'].default_value = 45.0
    stipple.inputs['Detail'].default_value = 4.0
    stipple.inputs['Roughness'].default_value = 0.65
    roller_map.inputs['Scale'].default_value = [0.3, 4.0, 1.0]
    roller.inputs['Scale'].default_value = 3.0
    roller.inputs['Detail'].default_value = 2.0
    roller.inputs['Roughness'].default_value = 0.5
    tone_ramp.color_ramp.elements[0].position = 0.25
    tone_ramp.color_ramp.elements[0].color = [0.584, 0.571, 0.533, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.75
    tone_ramp.color_ramp.elements[1].color = [0.723, 0.708, 0.672, 1.0]
    stipple_mix.inputs['Factor'].default_value = 0.2
    grit.inputs['Scale'].default_value = 300.0
    grit.inputs['Randomness'].default_value = 1.0
    grit.inputs['Smoothness'].default_value = 0.3
    relief.inputs['Value_001'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.35

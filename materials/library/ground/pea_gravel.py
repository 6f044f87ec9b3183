# matfarm: dialect=named blender=5.0
# family: ground
# name: Pea Gravel
# tags: ground, gravel, pea gravel, pebbles, rounded, beige, tan, brown, landscaping, path
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    pebbles = nodes.new('ShaderNodeTexVoronoi')
    dome = nodes.new('ShaderNodeMapRange')
    round_top = nodes.new('ShaderNodeMath')
    pebble_id = nodes.new('ShaderNodeTexVoronoi')
    palette = nodes.new('ShaderNodeValToRGB')
    gaps = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    pebbles.feature = 'SMOOTH_F1'
    round_top.operation = 'POWER'
    pebble_id.feature = 'F1'
    palette.color_ramp.interpolation = 'EASE'
    gaps.data_type = 'RGBA'
    gaps.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], pebbles.inputs['Vector'])
    links.new(pebbles.outputs['Distance'], dome.inputs['Value'])
    links.new(dome.outputs['Result'], round_top.inputs['Value'])
    links.new(coords.outputs['Object'], pebble_id.inputs['Vector'])
    links.new(pebble_id.outputs['Color'], palette.inputs['Fac'])
    links.new(palette.outputs['Color'], gaps.inputs['A'])
    links.new(round_top.outputs['Value'], gaps.inputs['B'])
    links.new(gaps.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(round_top.outputs['Value'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(round_top.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    pebbles.inputs['Scale'].default_value = 35.0
    pebbles.inputs['Smoothness'].default_value = 0.15
    pebble_id.inputs['Scale'].default_value = 35.0
    dome.inputs['From Min'].default_value = 0.9
    dome.inputs['From Max'].default_value = 0.15
    round_top.inputs['Value_001'].default_value = 0.5
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.16, 0.12, 0.08, 1.0]
    palette.color_ramp.elements[1].position = 1.0
    palette.color_ramp.elements[1].color = [0.5, 0.44, 0.36, 1.0]
    stop = palette.color_ramp.elements.new(0.25)
    stop.color = [0.36, 0.26, 0.17, 1.0]
    stop = palette.color_ramp.elements.new(0.5)
    stop.color = [0.28, 0.27, 0.25, 1.0]
    stop = palette.color_ramp.elements.new(0.75)
    stop.color = [0.44, 0.33, 0.22, 1.0]
    gaps.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.9
    rough.inputs['To Max'].default_value = 0.55
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.008

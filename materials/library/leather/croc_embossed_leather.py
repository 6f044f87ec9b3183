# matfarm: dialect=named blender=5.0
# family: leather
# name: Croc-Embossed Leather
# tags: leather, crocodile, embossed, scales, exotic, green, burgundy, glossy
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stretch = nodes.new('ShaderNodeMapping')
    scales = nodes.new('ShaderNodeTexVoronoi')
    cells = nodes.new('ShaderNodeTexVoronoi')
    dome = nodes.new('ShaderNodeMath')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    groove_ramp = nodes.new('ShaderNodeValToRGB')
    groove_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    scales.feature = 'DISTANCE_TO_EDGE'
    dome.operation = 'POWER'
    groove_mix.data_type = 'RGBA'
    groove_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], scales.inputs['Vector'])
    links.new(stretch.outputs['Vector'], cells.inputs['Vector'])
    links.new(scales.outputs['Distance'], dome.inputs['Value'])
    links.new(cells.outputs['Color'], tone_ramp.inputs['Fac'])
    links.new(dome.outputs['Value'], groove_ramp.inputs['Fac'])
    links.new(tone_ramp.outputs['Color'], groove_mix.inputs['A'])
    links.new(groove_ramp.outputs['Color'], groove_mix.inputs['B'])
    links.new(groove_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(dome.outputs['Value'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(dome.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stretch.inputs['Scale'].default_value = [1.0, 1.6, 1.0]
    scales.inputs['Scale'].default_value = 13.0
    scales.inputs['Randomness'].default_value = 0.6
    cells.inputs['Scale'].default_value = 13.0
    cells.inputs['Randomness'].default_value = 0.6
    dome.inputs['Value_001'].default_value = 0.45
    tone_ramp.color_ramp.elements[0].color = [0.08, 0.012, 0.015, 1.0]
    tone_ramp.color_ramp.elements[1].color = [0.16, 0.03, 0.03, 1.0]
    groove_ramp.color_ramp.elements[0].position = 0.0
    groove_ramp.color_ramp.elements[0].color = [0.1, 0.08, 0.08, 1.0]
    groove_ramp.color_ramp.elements[1].position = 0.35
    groove_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    groove_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.6
    rough.inputs['To Max'].default_value = 0.25
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.15
    bsdf.inputs['Coat Roughness'].default_value = 0.15
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.01

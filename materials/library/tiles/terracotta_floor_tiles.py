# matfarm: dialect=named blender=5.0
# family: tiles
# name: Terracotta Floor Tiles
# tags: tiles, terracotta, floor, square, rustic, matte, clay, orange
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    tiles = nodes.new('ShaderNodeTexBrick')
    clay = nodes.new('ShaderNodeTexNoise')
    clay_ramp = nodes.new('ShaderNodeValToRGB')
    blotch = nodes.new('ShaderNodeTexNoise')
    blotch_ramp = nodes.new('ShaderNodeValToRGB')
    blotch_mix = nodes.new('ShaderNodeMix')
    wax = nodes.new('ShaderNodeTexNoise')
    rough = nodes.new('ShaderNodeMapRange')
    rough_grout = nodes.new('ShaderNodeMath')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    blotch_mix.data_type = 'RGBA'
    blotch_mix.blend_type = 'MULTIPLY'
    rough_grout.operation = 'MAXIMUM'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'
    tiles.offset = 0.0
    tiles.offset_frequency = 2

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], tiles.inputs['Vector'])
    links.new(mapping.outputs['Vector'], clay.inputs['Vector'])
    links.new(mapping.outputs['Vector'], blotch.inputs['Vector'])
    links.new(mapping.outputs['Vector'], wax.inputs['Vector'])
    links.new(clay.outputs['Fac'], clay_ramp.inputs['Fac'])
    links.new(clay_ramp.outputs['Color'], tiles.inputs['Color1'])
    links.new(blotch.outputs['Fac'], blotch_ramp.inputs['Fac'])
    links.new(tiles.outputs['Color'], blotch_mix.inputs['A'])
    links.new(blotch_ramp.outputs['Color'], blotch_mix.inputs['B'])
    links.new(blotch_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(wax.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], rough_grout.inputs['Value'])
    links.new(tiles.outputs['Fac'], rough_grout.inputs['Value_001'])
    links.new(rough_grout.outputs['Value'], bsdf.inputs['Roughness'])
    links.new(tiles.outputs['Fac'], face.inputs['Value_001'])
    links.new(clay.outputs['Fac'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    tiles.inputs['Scale'].default_value = 1.0
    tiles.inputs['Brick Width'].default_value = 0.3
    tiles.inputs['Row Height'].default_value = 0.3
    tiles.inputs['Mortar Size'].default_value = 0.008
    tiles.inputs['Mortar Smooth'].default_value = 0.2
    tiles.inputs['Bias'].default_value = 0.0
    tiles.inputs['Color2'].default_value = [0.3, 0.09, 0.035, 1.0]
    tiles.inputs['Mortar'].default_value = [0.34, 0.3, 0.25, 1.0]
    clay.inputs['Scale'].default_value = 16.0
    clay.inputs['Detail'].default_value = 8.0
    clay.inputs['Roughness'].default_value = 0.6
    clay_ramp.color_ramp.elements[0].position = 0.3
    clay_ramp.color_ramp.elements[0].color = [0.36, 0.12, 0.045, 1.0]
    clay_ramp.color_ramp.elements[1].position = 0.7
    clay_ramp.color_ramp.elements[1].color = [0.52, 0.2, 0.08, 1.0]
    blotch.inputs['Scale'].default_value = 5.0
    blotch.inputs['Detail'].default_value = 6.0
    blotch_ramp.color_ramp.elements[0].position = 0.35
    blotch_ramp.color_ramp.elements[0].color = [0.7, 0.62, 0.55, 1.0]
    blotch_ramp.color_ramp.elements[1].position = 0.65
    blotch_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    blotch_mix.inputs['Factor'].default_value = 1.0
    wax.inputs['Scale'].default_value = 8.0
    wax.inputs['Detail'].default_value = 4.0
    rough.inputs['From Min'].default_value = 0.3
    rough.inputs['From Max'].default_value = 0.7
    rough.inputs['To Min'].default_value = 0.45
    rough.inputs['To Max'].default_value = 0.8
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.2
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.006

# matfarm: dialect=named blender=5.0
# family: ground
# name: Dry Garden Soil
# tags: ground, dirt, soil, earth, brown, clods, pebbles, dry
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    clods = nodes.new('ShaderNodeTexVoronoi')
    clod_shape = nodes.new('ShaderNodeMath')
    crumbs = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    moisture = nodes.new('ShaderNodeTexNoise')
    soil_ramp = nodes.new('ShaderNodeValToRGB')
    stones = nodes.new('ShaderNodeTexVoronoi')
    stone_ramp = nodes.new('ShaderNodeValToRGB')
    stone_mix = nodes.new('ShaderNodeMix')
    shade_ramp = nodes.new('ShaderNodeValToRGB')
    shade_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    clods.feature = 'SMOOTH_F1'
    clod_shape.operation = 'SUBTRACT'
    height.operation = 'MULTIPLY_ADD'
    stone_mix.data_type = 'RGBA'
    shade_mix.data_type = 'RGBA'
    shade_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], clods.inputs['Vector'])
    links.new(coords.outputs['Object'], crumbs.inputs['Vector'])
    links.new(coords.outputs['Object'], moisture.inputs['Vector'])
    links.new(coords.outputs['Object'], stones.inputs['Vector'])
    links.new(clods.outputs['Distance'], clod_shape.inputs['Value_001'])
    links.new(crumbs.outputs['Fac'], height.inputs['Value'])
    links.new(clod_shape.outputs['Value'], height.inputs['Value_002'])
    links.new(moisture.outputs['Fac'], soil_ramp.inputs['Fac'])
    links.new(stones.outputs['Distance'], stone_ramp.inputs['Fac'])
    links.new(stone_ramp.outputs['Alpha'], stone_mix.inputs['Factor'])
    links.new(soil_ramp.outputs['Color'], stone_mix.inputs['A'])
    links.new(stone_ramp.outputs['Color'], stone_mix.inputs['B'])
    links.new(height.outputs['Value'], shade_ramp.inputs['Fac'])
    links.new(stone_mix.outputs['Result'], shade_mix.inputs['A'])
    links.new(shade_ramp.outputs['Color'], shade_mix.inputs['B'])
    links.new(shade_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    clods.inputs['Scale'].default_value = 18.0
    clods.inputs['Smoothness'].default_value = 0.4
    clod_shape.inputs['Value'].default_value = 1.0
    crumbs.inputs['Scale'].default_value = 60.0
    crumbs.inputs['Detail'].default_value = 8.0
    crumbs.inputs['Roughness'].default_value = 0.7
    height.inputs['Value_001'].default_value = 0.6
    moisture.inputs['Scale'].default_value = 2.5
    moisture.inputs['Detail'].default_value = 6.0
    soil_ramp.color_ramp.elements[0].position = 0.35
    soil_ramp.color_ramp.elements[0].color = [0.06, 0.035, 0.02, 1.0]
    soil_ramp.color_ramp.elements[1].position = 0.7
    soil_ramp.color_ramp.elements[1].color = [0.17, 0.11, 0.065, 1.0]
    stones.inputs['Scale'].default_value = 35.0
    stones.inputs['Randomness'].default_value = 1.0
    stone_ramp.color_ramp.elements[0].position = 0.08
    stone_ramp.color_ramp.elements[0].color = [0.22, 0.2, 0.17, 1.0]
    stone_ramp.color_ramp.elements[0].alpha = 1.0
    stone_ramp.color_ramp.elements[1].position = 0.1
    stone_ramp.color_ramp.elements[1].color = [0.22, 0.2, 0.17, 1.0]
    stone_ramp.color_ramp.elements[1].alpha = 0.0
    shade_ramp.color_ramp.elements[0].position = 0.3
    shade_ramp.color_ramp.elements[0].color = [0.35, 0.35, 0.35, 1.0]
    shade_ramp.color_ramp.elements[1].position = 1.0
    shade_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    shade_mix.inputs['Factor'].default_value = 1.0
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.01

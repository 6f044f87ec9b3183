# matfarm: dialect=named blender=5.0
# family: ground
# name: Light Dusty Soil
# tags: ground, soil, dirt, light brown, tan, dusty, dry, path, compacted, pebbles
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    dust = nodes.new('ShaderNodeTexNoise')
    dust_ramp = nodes.new('ShaderNodeValToRGB')
    stones = nodes.new('ShaderNodeTexVoronoi')
    stone_mask = nodes.new('ShaderNodeMapRange')
    stone_tint = nodes.new('ShaderNodeTexVoronoi')
    stone_ramp = nodes.new('ShaderNodeValToRGB')
    stone_mix = nodes.new('ShaderNodeMix')
    grit = nodes.new('ShaderNodeTexWhiteNoise')
    grit_mix = nodes.new('ShaderNodeMix')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    stones.feature = 'F1'
    stone_tint.feature = 'F1'
    stone_mix.data_type = 'RGBA'
    grit_mix.data_type = 'RGBA'
    grit_mix.blend_type = 'OVERLAY'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], dust.inputs['Vector'])
    links.new(dust.outputs['Fac'], dust_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], stones.inputs['Vector'])
    links.new(stones.outputs['Distance'], stone_mask.inputs['Value'])
    links.new(coords.outputs['Object'], stone_tint.inputs['Vector'])
    links.new(stone_tint.outputs['Color'], stone_ramp.inputs['Fac'])
    links.new(stone_mask.outputs['Result'], stone_mix.inputs['Factor'])
    links.new(dust_ramp.outputs['Color'], stone_mix.inputs['A'])
    links.new(stone_ramp.outputs['Color'], stone_mix.inputs['B'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(stone_mix.outputs['Result'], grit_mix.inputs['A'])
    links.new(grit.outputs['Color'], grit_mix.inputs['B'])
    links.new(grit_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(dust.outputs['Fac'], height.inputs['Value'])
    links.new(stone_mask.outputs['Result'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    dust.inputs['Scale'].default_value = 6.0
    dust.inputs['Detail'].default_value = 12.0
    dust.inputs['Roughness'].default_value = 0.65
    dust_ramp.color_ramp.elements[0].position = 0.3
    dust_ramp.color_ramp.elements[0].color = [0.15, 0.1, 0.06, 1.0]
    dust_ramp.color_ramp.elements[1].position = 0.7
    dust_ramp.color_ramp.elements[1].color = [0.36, 0.27, 0.18, 1.0]
    stones.inputs['Scale'].default_value = 18.0
    stone_mask.inputs['From Min'].default_value = 0.3
    stone_mask.inputs['From Max'].default_value = 0.24
    stone_tint.inputs['Scale'].default_value = 18.0
    stone_ramp.color_ramp.elements[0].position = 0.0
    stone_ramp.color_ramp.elements[0].color = [0.18, 0.16, 0.14, 1.0]
    stone_ramp.color_ramp.elements[1].position = 1.0
    stone_ramp.color_ramp.elements[1].color = [0.42, 0.36, 0.28, 1.0]
    grit_mix.inputs['Factor'].default_value = 0.3
    height.inputs['Value_001'].default_value = 0.4
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.006

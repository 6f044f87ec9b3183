# matfarm: dialect=named blender=5.0
# family: ground
# name: Wet Mud
# tags: ground, mud, wet, brown, puddles, glossy, sludge, muddy, clay, rainy
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    swirl = nodes.new('ShaderNodeTexNoise')
    swirl_warp = nodes.new('ShaderNodeMix')
    sludge = nodes.new('ShaderNodeTexNoise')
    mud_ramp = nodes.new('ShaderNodeValToRGB')
    puddles = nodes.new('ShaderNodeTexNoise')
    water = nodes.new('ShaderNodeMapRange')
    water_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    flatten = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    swirl_warp.data_type = 'VECTOR'
    water_mix.data_type = 'RGBA'
    water_mix.blend_type = 'MULTIPLY'
    flatten.operation = 'MULTIPLY'

    links.new(coords.outputs['Object'], swirl.inputs['Vector'])
    links.new(coords.outputs['Object'], swirl_warp.inputs['A'])
    links.new(swirl.outputs['Color'], swirl_warp.inputs['B'])
    links.new(swirl_warp.outputs['Result'], sludge.inputs['Vector'])
    links.new(sludge.outputs['Fac'], mud_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], puddles.inputs['Vector'])
    links.new(puddles.outputs['Fac'], water.inputs['Value'])
    links.new(water.outputs['Result'], water_mix.inputs['Factor'])
    links.new(mud_ramp.outputs['Color'], water_mix.inputs['A'])
    links.new(water_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(water.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(sludge.outputs['Fac'], flatten.inputs['Value'])
    links.new(rough.outputs['Result'], flatten.inputs['Value_001'])
    links.new(flatten.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    swirl.inputs['Scale'].default_value = 3.0
    swirl.inputs['Detail'].default_value = 4.0
    swirl_warp.inputs['Factor'].default_value = 0.3
    sludge.inputs['Scale'].default_value = 9.0
    sludge.inputs['Detail'].default_value = 10.0
    sludge.inputs['Roughness'].default_value = 0.6
    mud_ramp.color_ramp.elements[0].position = 0.3
    mud_ramp.color_ramp.elements[0].color = [0.016, 0.01, 0.005, 1.0]
    mud_ramp.color_ramp.elements[1].position = 0.75
    mud_ramp.color_ramp.elements[1].color = [0.05, 0.032, 0.017, 1.0]
    puddles.inputs['Scale'].default_value = 1.8
    puddles.inputs['Detail'].default_value = 6.0
    water.inputs['From Min'].default_value = 0.5
    water.inputs['From Max'].default_value = 0.6
    water_mix.inputs['B'].default_value = [0.45, 0.42, 0.4, 1.0]
    rough.inputs['To Min'].default_value = 0.8
    rough.inputs['To Max'].default_value = 0.05
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.9
    bump.inputs['Distance'].default_value = 0.01

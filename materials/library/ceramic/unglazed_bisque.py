# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Unglazed Bisque
# tags: ceramic, bisque, unglazed, biscuit, matte, pale pink, off-white, clay, porous, pottery
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    clay = nodes.new('ShaderNodeTexNoise')
    clay_ramp = nodes.new('ShaderNodeValToRGB')
    grog = nodes.new('ShaderNodeTexVoronoi')
    grog_ramp = nodes.new('ShaderNodeValToRGB')
    grog_mix = nodes.new('ShaderNodeMix')
    throw = nodes.new('ShaderNodeTexWave')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    grog.feature = 'F1'
    grog_mix.data_type = 'RGBA'
    grog_mix.blend_type = 'MULTIPLY'
    throw.wave_type = 'RINGS'
    throw.rings_direction = 'Z'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], clay.inputs['Vector'])
    links.new(clay.outputs['Fac'], clay_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], grog.inputs['Vector'])
    links.new(grog.outputs['Distance'], grog_ramp.inputs['Fac'])
    links.new(clay_ramp.outputs['Color'], grog_mix.inputs['A'])
    links.new(grog_ramp.outputs['Color'], grog_mix.inputs['B'])
    links.new(grog_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(coords.outputs['Object'], throw.inputs['Vector'])
    links.new(throw.outputs['Fac'], height.inputs['Value'])
    links.new(clay.outputs['Fac'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    clay.inputs['Scale'].default_value = 40.0
    clay.inputs['Detail'].default_value = 6.0
    clay.inputs['Roughness'].default_value = 0.6
    clay_ramp.color_ramp.elements[0].position = 0.3
    clay_ramp.color_ramp.elements[0].color = [0.5, 0.38, 0.32, 1.0]
    clay_ramp.color_ramp.elements[1].position = 0.7
    clay_ramp.color_ramp.elements[1].color = [0.6, 0.48, 0.41, 1.0]
    grog.inputs['Scale'].default_value = 200.0
    grog_ramp.color_ramp.elements[0].position = 0.0
    grog_ramp.color_ramp.elements[0].color = [0.75, 0.68, 0.64, 1.0]
    grog_ramp.color_ramp.elements[1].position = 0.1
    grog_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    grog_mix.inputs['Factor'].default_value = 1.0
    throw.inputs['Scale'].default_value = 6.0
    throw.inputs['Distortion'].default_value = 1.5
    throw.inputs['Detail'].default_value = 2.0
    height.inputs['Value_001'].default_value = 0.3
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.002

# matfarm: dialect=named blender=5.0
# family: metal
# name: Hammered Brass
# tags: metal, brass, hammered, dimpled, gold, yellow, warm, handmade, tray
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    jitter = nodes.new('ShaderNodeTexNoise')
    warp = nodes.new('ShaderNodeMix')
    facets = nodes.new('ShaderNodeTexVoronoi')
    cup = nodes.new('ShaderNodeMath')
    tarnish = nodes.new('ShaderNodeTexNoise')
    brass_ramp = nodes.new('ShaderNodeValToRGB')
    dent_dark = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp.data_type = 'VECTOR'
    facets.feature = 'SMOOTH_F1'
    cup.operation = 'SQRT'
    dent_dark.data_type = 'RGBA'
    dent_dark.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], jitter.inputs['Vector'])
    links.new(coords.outputs['Object'], warp.inputs['A'])
    links.new(jitter.outputs['Color'], warp.inputs['B'])
    links.new(warp.outputs['Result'], facets.inputs['Vector'])
    links.new(facets.outputs['Distance'], cup.inputs['Value'])
    links.new(coords.outputs['Object'], tarnish.inputs['Vector'])
    links.new(tarnish.outputs['Fac'], brass_ramp.inputs['Fac'])
    links.new(brass_ramp.outputs['Color'], dent_dark.inputs['A'])
    links.new(facets.outputs['Color'], dent_dark.inputs['B'])
    links.new(dent_dark.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(tarnish.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(cup.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    jitter.inputs['Scale'].default_value = 6.0
    jitter.inputs['Detail'].default_value = 2.0
    warp.inputs['Factor'].default_value = 0.015
    facets.inputs['Scale'].default_value = 22.0
    facets.inputs['Smoothness'].default_value = 0.3
    facets.inputs['Randomness'].default_value = 0.85
    tarnish.inputs['Scale'].default_value = 3.0
    tarnish.inputs['Detail'].default_value = 8.0
    tarnish.inputs['Roughness'].default_value = 0.6
    brass_ramp.color_ramp.elements[0].position = 0.3
    brass_ramp.color_ramp.elements[0].color = [0.66, 0.34, 0.07, 1.0]
    brass_ramp.color_ramp.elements[1].position = 0.72
    brass_ramp.color_ramp.elements[1].color = [1.0, 0.62, 0.2, 1.0]
    dent_dark.inputs['Factor'].default_value = 0.15
    rough.inputs['To Min'].default_value = 0.18
    rough.inputs['To Max'].default_value = 0.4
    bsdf.inputs['Metallic'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.7
    bump.inputs['Distance'].default_value = 0.012

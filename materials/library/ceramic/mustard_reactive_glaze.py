# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Mustard Reactive Glaze
# tags: ceramic, glazed, mustard, yellow, ochre, reactive glaze, glossy, variegated, pottery
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    flow = nodes.new('ShaderNodeMapping')
    runs = nodes.new('ShaderNodeTexWave')
    run_ramp = nodes.new('ShaderNodeValToRGB')
    mottle = nodes.new('ShaderNodeTexVoronoi')
    mottle_ramp = nodes.new('ShaderNodeValToRGB')
    speckle = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    runs.wave_type = 'BANDS'
    runs.bands_direction = 'Y'
    runs.wave_profile = 'SIN'
    mottle.feature = 'SMOOTH_F1'
    speckle.data_type = 'RGBA'
    speckle.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], flow.inputs['Vector'])
    links.new(flow.outputs['Vector'], runs.inputs['Vector'])
    links.new(runs.outputs['Fac'], run_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], mottle.inputs['Vector'])
    links.new(mottle.outputs['Distance'], mottle_ramp.inputs['Fac'])
    links.new(run_ramp.outputs['Color'], speckle.inputs['A'])
    links.new(mottle_ramp.outputs['Color'], speckle.inputs['B'])
    links.new(speckle.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(runs.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    flow.inputs['Scale'].default_value = [1.5, 0.5, 1.0]
    runs.inputs['Scale'].default_value = 1.5
    runs.inputs['Distortion'].default_value = 10.0
    runs.inputs['Detail'].default_value = 8.0
    runs.inputs['Detail Scale'].default_value = 1.5
    run_ramp.color_ramp.elements[0].position = 0.15
    run_ramp.color_ramp.elements[0].color = [0.1, 0.045, 0.008, 1.0]
    run_ramp.color_ramp.elements[1].position = 0.85
    run_ramp.color_ramp.elements[1].color = [0.3, 0.16, 0.015, 1.0]
    stop = run_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.22, 0.11, 0.01, 1.0]
    mottle.inputs['Scale'].default_value = 60.0
    mottle.inputs['Smoothness'].default_value = 0.5
    mottle_ramp.color_ramp.elements[0].position = 0.0
    mottle_ramp.color_ramp.elements[0].color = [0.6, 0.5, 0.4, 1.0]
    mottle_ramp.color_ramp.elements[1].position = 0.2
    mottle_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    speckle.inputs['Factor'].default_value = 1.0
    bsdf.inputs['Roughness'].default_value = 0.08
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.6
    bsdf.inputs['Coat Roughness'].default_value = 0.03
    bump.inputs['Strength'].default_value = 0.15
    bump.inputs['Distance'].default_value = 0.002

# matfarm: dialect=named blender=5.0
# family: stone
# name: Taj Quartzite
# tags: stone, quartzite, cream, white, beige veins, crystalline, sparkle, polished, countertop
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    flow = nodes.new('ShaderNodeTexMagic')
    flow_warp = nodes.new('ShaderNodeMix')
    drift = nodes.new('ShaderNodeTexNoise')
    drift_ramp = nodes.new('ShaderNodeValToRGB')
    crystals = nodes.new('ShaderNodeTexVoronoi')
    crystal_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    flow.turbulence_depth = 3
    flow_warp.data_type = 'VECTOR'
    crystals.feature = 'F1'
    crystal_mix.data_type = 'RGBA'
    crystal_mix.blend_type = 'SOFT_LIGHT'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], flow.inputs['Vector'])
    links.new(mapping.outputs['Vector'], flow_warp.inputs['A'])
    links.new(flow.outputs['Color'], flow_warp.inputs['B'])
    links.new(flow_warp.outputs['Result'], drift.inputs['Vector'])
    links.new(drift.outputs['Fac'], drift_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], crystals.inputs['Vector'])
    links.new(drift_ramp.outputs['Color'], crystal_mix.inputs['A'])
    links.new(crystals.outputs['Color'], crystal_mix.inputs['B'])
    links.new(crystal_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(crystals.outputs['Distance'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(drift.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Scale'].default_value = [0.7, 1.6, 1.0]
    flow.inputs['Scale'].default_value = 0.7
    flow.inputs['Distortion'].default_value = 1.0
    flow_warp.inputs['Factor'].default_value = 0.12
    drift.inputs['Scale'].default_value = 1.8
    drift.inputs['Detail'].default_value = 8.0
    drift.inputs['Roughness'].default_value = 0.6
    drift_ramp.color_ramp.elements[0].position = 0.25
    drift_ramp.color_ramp.elements[0].color = [0.4, 0.32, 0.22, 1.0]
    drift_ramp.color_ramp.elements[1].position = 0.7
    drift_ramp.color_ramp.elements[1].color = [0.78, 0.74, 0.66, 1.0]
    stop = drift_ramp.color_ramp.elements.new(0.45)
    stop.color = [0.6, 0.52, 0.4, 1.0]
    crystals.inputs['Scale'].default_value = 150.0
    crystal_mix.inputs['Factor'].default_value = 0.3
    rough.inputs['To Min'].default_value = 0.08
    rough.inputs['To Max'].default_value = 0.2
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.3
    bsdf.inputs['Coat Roughness'].default_value = 0.05
    bump.inputs['Strength'].default_value = 0.04
    bump.inputs['Distance'].default_value = 0.001

# matfarm: dialect=named blender=5.0
# family: ground
# name: White Beach Sand
# tags: ground, sand, white, fine, beach, tropical, grains, light, soft
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grains = nodes.new('ShaderNodeTexWhiteNoise')
    grain_ramp = nodes.new('ShaderNodeValToRGB')
    drifts = nodes.new('ShaderNodeTexNoise')
    drift_mix = nodes.new('ShaderNodeMix')
    prints = nodes.new('ShaderNodeTexVoronoi')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    drift_mix.data_type = 'RGBA'
    drift_mix.blend_type = 'OVERLAY'
    prints.feature = 'SMOOTH_F1'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], grains.inputs['Vector'])
    links.new(grains.outputs['Value'], grain_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], drifts.inputs['Vector'])
    links.new(grain_ramp.outputs['Color'], drift_mix.inputs['A'])
    links.new(drifts.outputs['Color'], drift_mix.inputs['B'])
    links.new(drift_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(coords.outputs['Object'], prints.inputs['Vector'])
    links.new(prints.outputs['Distance'], height.inputs['Value'])
    links.new(drifts.outputs['Fac'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grain_ramp.color_ramp.elements[0].position = 0.0
    grain_ramp.color_ramp.elements[0].color = [0.32, 0.3, 0.26, 1.0]
    grain_ramp.color_ramp.elements[1].position = 1.0
    grain_ramp.color_ramp.elements[1].color = [0.7, 0.68, 0.62, 1.0]
    stop = grain_ramp.color_ramp.elements.new(0.6)
    stop.color = [0.58, 0.56, 0.5, 1.0]
    drifts.inputs['Scale'].default_value = 3.0
    drifts.inputs['Detail'].default_value = 6.0
    drift_mix.inputs['Factor'].default_value = 0.25
    prints.inputs['Scale'].default_value = 12.0
    prints.inputs['Smoothness'].default_value = 1.0
    height.inputs['Value_001'].default_value = 0.5
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.02

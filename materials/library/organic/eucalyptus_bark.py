# matfarm: dialect=named blender=5.0
# family: organic
# name: Eucalyptus Bark
# tags: organic, bark, eucalyptus, gum tree, patchy, peeling, cream, grey, smooth
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    drift = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    patch_stretch = nodes.new('ShaderNodeMapping')
    patches = nodes.new('ShaderNodeTexVoronoi')
    edges = nodes.new('ShaderNodeTexVoronoi')
    patch_ramp = nodes.new('ShaderNodeValToRGB')
    rim = nodes.new('ShaderNodeMapRange')
    rim_dark = nodes.new('ShaderNodeMath')
    rim_mix = nodes.new('ShaderNodeMix')
    fine = nodes.new('ShaderNodeTexNoise')
    step = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'RGBA'
    warp_mix.blend_type = 'LINEAR_LIGHT'
    edges.feature = 'DISTANCE_TO_EDGE'
    rim_dark.operation = 'MULTIPLY'
    rim_mix.data_type = 'RGBA'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], drift.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(drift.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], patch_stretch.inputs['Vector'])
    links.new(patch_stretch.outputs['Vector'], patches.inputs['Vector'])
    links.new(patch_stretch.outputs['Vector'], edges.inputs['Vector'])
    links.new(patches.outputs['Color'], patch_ramp.inputs['Fac'])
    links.new(edges.outputs['Distance'], rim.inputs['Value'])
    links.new(rim.outputs['Result'], rim_dark.inputs['Value'])
    links.new(rim_dark.outputs['Value'], rim_mix.inputs['Factor'])
    links.new(patch_ramp.outputs['Color'], rim_mix.inputs['A'])
    links.new(coords.outputs['Object'], fine.inputs['Vector'])
    links.new(edges.outputs['Distance'], step.inputs['Value'])
    links.new(fine.outputs['Fac'], height.inputs['Value'])
    links.new(step.outputs['Result'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(rim_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    drift.inputs['Scale'].default_value = 3.0
    drift.inputs['Detail'].default_value = 5.0
    drift.inputs['Roughness'].default_value = 0.5
    warp_mix.inputs['Factor'].default_value = 0.12
    patch_stretch.inputs['Scale'].default_value = [1.0, 0.35, 1.0]
    patches.inputs['Scale'].default_value = 6.0
    patches.inputs['Randomness'].default_value = 1.0
    edges.inputs['Scale'].default_value = 6.0
    edges.inputs['Randomness'].default_value = 1.0
    patch_ramp.color_ramp.elements[0].position = 0.0
    patch_ramp.color_ramp.elements[0].color = [0.624, 0.578, 0.456, 1.0]
    patch_ramp.color_ramp.elements[1].position = 0.3
    patch_ramp.color_ramp.elements[1].color = [0.332, 0.337, 0.27, 1.0]
    stop = patch_ramp.color_ramp.elements.new(0.55)
    stop.color = [0.546, 0.254, 0.107, 1.0]
    stop = patch_ramp.color_ramp.elements.new(0.75)
    stop.color = [0.687, 0.651, 0.539, 1.0]
    stop = patch_ramp.color_ramp.elements.new(0.9)
    stop.color = [0.262, 0.258, 0.122, 1.0]
    rim.inputs['From Min'].default_value = 0.0
    rim.inputs['From Max'].default_value = 0.03
    rim.inputs['To Min'].default_value = 1.0
    rim.inputs['To Max'].default_value = 0.0
    rim_dark.inputs['Value_001'].default_value = 0.7
    rim_mix.inputs['B'].default_value = [0.107, 0.087, 0.06, 1.0]
    fine.inputs['Scale'].default_value = 60.0
    fine.inputs['Detail'].default_value = 3.0
    fine.inputs['Roughness'].default_value = 0.5
    step.inputs['From Min'].default_value = 0.0
    step.inputs['From Max'].default_value = 0.05
    step.inputs['To Min'].default_value = 0.0
    step.inputs['To Max'].default_value = 1.0
    height.inputs['Value_001'].default_value = 0.1
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.004
    bsdf.inputs['Roughness'].default_value = 0.65
    bsdf.inputs['Specular IOR Level'].default_value = 0.4

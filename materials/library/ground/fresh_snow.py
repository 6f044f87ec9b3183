# matfarm: dialect=named blender=5.0
# family: ground
# name: Fresh Snow
# tags: ground, snow, white, fresh, powder, winter, sparkle, soft, cold, blue shadows
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    drifts = nodes.new('ShaderNodeTexNoise')
    clumps = nodes.new('ShaderNodeTexVoronoi')
    surface = nodes.new('ShaderNodeMath')
    snow_ramp = nodes.new('ShaderNodeValToRGB')
    glints = nodes.new('ShaderNodeTexWhiteNoise')
    glint_ramp = nodes.new('ShaderNodeValToRGB')
    sparkle = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    clumps.feature = 'SMOOTH_F1'
    surface.operation = 'MULTIPLY_ADD'
    sparkle.data_type = 'RGBA'
    sparkle.blend_type = 'LIGHTEN'

    links.new(coords.outputs['Object'], drifts.inputs['Vector'])
    links.new(coords.outputs['Object'], clumps.inputs['Vector'])
    links.new(clumps.outputs['Distance'], surface.inputs['Value'])
    links.new(drifts.outputs['Fac'], surface.inputs['Value_002'])
    links.new(surface.outputs['Value'], snow_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], glints.inputs['Vector'])
    links.new(glints.outputs['Value'], glint_ramp.inputs['Fac'])
    links.new(snow_ramp.outputs['Color'], sparkle.inputs['A'])
    links.new(glint_ramp.outputs['Color'], sparkle.inputs['B'])
    links.new(sparkle.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(surface.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    drifts.inputs['Scale'].default_value = 2.0
    drifts.inputs['Detail'].default_value = 6.0
    clumps.inputs['Scale'].default_value = 25.0
    clumps.inputs['Smoothness'].default_value = 0.8
    surface.inputs['Value_001'].default_value = 0.6
    snow_ramp.color_ramp.elements[0].position = 0.3
    snow_ramp.color_ramp.elements[0].color = [0.36, 0.41, 0.5, 1.0]
    snow_ramp.color_ramp.elements[1].position = 0.75
    snow_ramp.color_ramp.elements[1].color = [0.78, 0.8, 0.82, 1.0]
    glint_ramp.color_ramp.elements[0].position = 0.95
    glint_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    glint_ramp.color_ramp.elements[1].position = 1.0
    glint_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    sparkle.inputs['Factor'].default_value = 1.0
    bsdf.inputs['Roughness'].default_value = 0.6
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.02

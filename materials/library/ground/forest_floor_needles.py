# matfarm: dialect=named blender=5.0
# family: ground
# name: Forest Floor with Pine Needles
# tags: ground, forest floor, pine needles, brown, orange, duff, litter, woodland, soil
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    dir_a = nodes.new('ShaderNodeMapping')
    dir_b = nodes.new('ShaderNodeMapping')
    dir_c = nodes.new('ShaderNodeMapping')
    needles_a = nodes.new('ShaderNodeTexNoise')
    needles_b = nodes.new('ShaderNodeTexNoise')
    needles_c = nodes.new('ShaderNodeTexNoise')
    ridge_a = nodes.new('ShaderNodeMapRange')
    ridge_b = nodes.new('ShaderNodeMapRange')
    ridge_c = nodes.new('ShaderNodeMapRange')
    top_ab = nodes.new('ShaderNodeMath')
    litter = nodes.new('ShaderNodeMath')
    needle_ramp = nodes.new('ShaderNodeValToRGB')
    soil = nodes.new('ShaderNodeTexNoise')
    soil_ramp = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    dir_a.vector_type = 'TEXTURE'
    dir_b.vector_type = 'TEXTURE'
    dir_c.vector_type = 'TEXTURE'
    ridge_a.interpolation_type = 'SMOOTHSTEP'
    ridge_b.interpolation_type = 'SMOOTHSTEP'
    ridge_c.interpolation_type = 'SMOOTHSTEP'
    top_ab.operation = 'MAXIMUM'
    litter.operation = 'MAXIMUM'
    surface.data_type = 'RGBA'

    links.new(coords.outputs['Object'], dir_a.inputs['Vector'])
    links.new(coords.outputs['Object'], dir_b.inputs['Vector'])
    links.new(coords.outputs['Object'], dir_c.inputs['Vector'])
    links.new(dir_a.outputs['Vector'], needles_a.inputs['Vector'])
    links.new(dir_b.outputs['Vector'], needles_b.inputs['Vector'])
    links.new(dir_c.outputs['Vector'], needles_c.inputs['Vector'])
    links.new(needles_a.outputs['Fac'], ridge_a.inputs['Value'])
    links.new(needles_b.outputs['Fac'], ridge_b.inputs['Value'])
    links.new(needles_c.outputs['Fac'], ridge_c.inputs['Value'])
    links.new(ridge_a.outputs['Result'], top_ab.inputs['Value'])
    links.new(ridge_b.outputs['Result'], top_ab.inputs['Value_001'])
    links.new(top_ab.outputs['Value'], litter.inputs['Value'])
    links.new(ridge_c.outputs['Result'], litter.inputs['Value_001'])
    links.new(needles_a.outputs['Color'], needle_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], soil.inputs['Vector'])
    links.new(soil.outputs['Fac'], soil_ramp.inputs['Fac'])
    links.new(litter.outputs['Value'], surface.inputs['Factor'])
    links.new(soil_ramp.outputs['Color'], surface.inputs['A'])
    links.new(needle_ramp.outputs['Color'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(litter.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    dir_a.inputs['Rotation'].default_value = [0.0, 0.0, 0.2]
    dir_a.inputs['Scale'].default_value = [0.08, 0.004, 1.0]
    dir_b.inputs['Rotation'].default_value = [0.0, 0.0, 1.3]
    dir_b.inputs['Scale'].default_value = [0.07, 0.004, 1.0]
    dir_c.inputs['Rotation'].default_value = [0.0, 0.0, 2.4]
    dir_c.inputs['Scale'].default_value = [0.09, 0.004, 1.0]
    needles_a.inputs['Scale'].default_value = 1.0
    needles_a.inputs['Detail'].default_value = 1.0
    needles_b.inputs['Scale'].default_value = 1.0
    needles_b.inputs['Detail'].default_value = 1.0
    needles_c.inputs['Scale'].default_value = 1.0
    needles_c.inputs['Detail'].default_value = 1.0
    ridge_a.inputs['From Min'].default_value = 0.6
    ridge_a.inputs['From Max'].default_value = 0.7
    ridge_b.inputs['From Min'].default_value = 0.6
    ridge_b.inputs['From Max'].default_value = 0.7
    ridge_c.inputs['From Min'].default_value = 0.6
    ridge_c.inputs['From Max'].default_value = 0.7
    needle_ramp.color_ramp.elements[0].position = 0.3
    needle_ramp.color_ramp.elements[0].color = [0.14, 0.06, 0.02, 1.0]
    needle_ramp.color_ramp.elements[1].position = 0.7
    needle_ramp.color_ramp.elements[1].color = [0.36, 0.17, 0.06, 1.0]
    soil.inputs['Scale'].default_value = 12.0
    soil.inputs['Detail'].default_value = 8.0
    soil_ramp.color_ramp.elements[0].position = 0.3
    soil_ramp.color_ramp.elements[0].color = [0.015, 0.01, 0.006, 1.0]
    soil_ramp.color_ramp.elements[1].position = 0.7
    soil_ramp.color_ramp.elements[1].color = [0.07, 0.04, 0.02, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.8
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.9
    bump.inputs['Distance'].default_value = 0.005

# matfarm: dialect=named blender=5.0
# family: ground
# name: Dark Wet Soil
# tags: ground, soil, dirt, dark brown, wet, damp, earth, garden bed, topsoil, rich
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    crumbs = nodes.new('ShaderNodeTexVoronoi')
    crumb_shape = nodes.new('ShaderNodeMath')
    lumps = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    soil_ramp = nodes.new('ShaderNodeValToRGB')
    wet = nodes.new('ShaderNodeTexNoise')
    wet_mask = nodes.new('ShaderNodeMapRange')
    darken = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    crumbs.feature = 'F1'
    crumb_shape.operation = 'SQRT'
    height.operation = 'MULTIPLY_ADD'
    darken.data_type = 'RGBA'
    darken.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], crumbs.inputs['Vector'])
    links.new(crumbs.outputs['Distance'], crumb_shape.inputs['Value'])
    links.new(coords.outputs['Object'], lumps.inputs['Vector'])
    links.new(crumb_shape.outputs['Value'], height.inputs['Value'])
    links.new(lumps.outputs['Fac'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], soil_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], wet.inputs['Vector'])
    links.new(wet.outputs['Fac'], wet_mask.inputs['Value'])
    links.new(wet_mask.outputs['Result'], darken.inputs['Factor'])
    links.new(soil_ramp.outputs['Color'], darken.inputs['A'])
    links.new(darken.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(wet_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    crumbs.inputs['Scale'].default_value = 30.0
    lumps.inputs['Scale'].default_value = 8.0
    lumps.inputs['Detail'].default_value = 10.0
    lumps.inputs['Roughness'].default_value = 0.65
    height.inputs['Value_001'].default_value = -0.4
    soil_ramp.color_ramp.elements[0].position = 0.1
    soil_ramp.color_ramp.elements[0].color = [0.012, 0.007, 0.004, 1.0]
    soil_ramp.color_ramp.elements[1].position = 0.6
    soil_ramp.color_ramp.elements[1].color = [0.075, 0.045, 0.025, 1.0]
    wet.inputs['Scale'].default_value = 2.5
    wet.inputs['Detail'].default_value = 5.0
    wet_mask.inputs['From Min'].default_value = 0.45
    wet_mask.inputs['From Max'].default_value = 0.65
    darken.inputs['B'].default_value = [0.55, 0.52, 0.5, 1.0]
    rough.inputs['To Min'].default_value = 0.85
    rough.inputs['To Max'].default_value = 0.55
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.008

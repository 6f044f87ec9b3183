# matfarm: dialect=named blender=5.0
# family: concrete
# name: Grey Satin Wall Paint
# tags: paint, wall, grey, satin, smooth, brushed, interior, modern
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stroke_map = nodes.new('ShaderNodeMapping')
    strokes = nodes.new('ShaderNodeTexNoise')
    fine = nodes.new('ShaderNodeTexNoise')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], stroke_map.inputs['Vector'])
    links.new(stroke_map.outputs['Vector'], strokes.inputs['Vector'])
    links.new(coords.outputs['Object'], fine.inputs['Vector'])
    links.new(strokes.outputs['Fac'], tone_ramp.inputs['Fac'])
    links.new(fine.outputs['Fac'], height.inputs['Value'])
    links.new(strokes.outputs['Fac'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(tone_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stroke_map.inputs['Rotation'].default_value = [0.0, 0.0, 0.2]
    stroke_map.inputs['Scale'].default_value = [1.0, 12.0, 1.0]
    strokes.inputs['Scale'].default_value = 4.0
    strokes.inputs['Detail'].default_value = 4.0
    strokes.inputs['Roughness'].default_value = 0.5
    fine.inputs['Scale'].default_value = 150.0
    fine.inputs['Detail'].default_value = 2.0
    fine.inputs['Roughness'].default_value = 0.5
    tone_ramp.color_ramp.elements[0].position = 0.3
    tone_ramp.color_ramp.elements[0].color = [0.153, 0.156, 0.15, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.7
    tone_ramp.color_ramp.elements[1].color = [0.195, 0.198, 0.191, 1.0]
    height.inputs['Value_001'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.25
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.4
    bsdf.inputs['Specular IOR Level'].default_value = 0.45

# matfarm: dialect=named blender=5.0
# family: concrete
# name: Ochre Venetian Plaster
# tags: plaster, venetian, polished, trowel, ochre, warm, wall, interior
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    swirl = nodes.new('ShaderNodeTexNoise')
    strokes = nodes.new('ShaderNodeTexVoronoi')
    stroke_ramp = nodes.new('ShaderNodeValToRGB')
    cloud = nodes.new('ShaderNodeTexNoise')
    cloud_ramp = nodes.new('ShaderNodeValToRGB')
    burnish = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    burnish.data_type = 'RGBA'
    burnish.blend_type = 'MULTIPLY'
    strokes.feature = 'SMOOTH_F1'

    links.new(coords.outputs['Object'], swirl.inputs['Vector'])
    links.new(swirl.outputs['Color'], strokes.inputs['Vector'])
    links.new(strokes.outputs['Distance'], stroke_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], cloud.inputs['Vector'])
    links.new(cloud.outputs['Fac'], cloud_ramp.inputs['Fac'])
    links.new(cloud_ramp.outputs['Color'], burnish.inputs['A'])
    links.new(stroke_ramp.outputs['Color'], burnish.inputs['B'])
    links.new(burnish.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(strokes.outputs['Distance'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(strokes.outputs['Distance'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    swirl.inputs['Scale'].default_value = 1.5
    swirl.inputs['Detail'].default_value = 3.0
    swirl.inputs['Distortion'].default_value = 0.5
    strokes.inputs['Scale'].default_value = 14.0
    strokes.inputs['Smoothness'].default_value = 0.6
    strokes.inputs['Randomness'].default_value = 1.0
    stroke_ramp.color_ramp.elements[0].position = 0.0
    stroke_ramp.color_ramp.elements[0].color = [0.55, 0.5, 0.45, 1.0]
    stroke_ramp.color_ramp.elements[1].position = 0.6
    stroke_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    cloud.inputs['Scale'].default_value = 6.0
    cloud.inputs['Detail'].default_value = 12.0
    cloud_ramp.color_ramp.elements[0].position = 0.4
    cloud_ramp.color_ramp.elements[0].color = [0.3, 0.17, 0.07, 1.0]
    cloud_ramp.color_ramp.elements[1].position = 0.6
    cloud_ramp.color_ramp.elements[1].color = [0.52, 0.36, 0.17, 1.0]
    burnish.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.2
    rough.inputs['To Max'].default_value = 0.5
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.002

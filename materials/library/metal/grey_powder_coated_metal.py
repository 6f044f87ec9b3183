# matfarm: dialect=named blender=5.0
# family: metal
# name: Grey Powder-Coated Metal
# tags: metal, painted, powder coat, grey, satin, orange peel, smooth, cabinet, enclosure
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    peel = nodes.new('ShaderNodeTexNoise')
    cloud = nodes.new('ShaderNodeTexNoise')
    tone = nodes.new('ShaderNodeValToRGB')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    links.new(coords.outputs['Object'], peel.inputs['Vector'])
    links.new(coords.outputs['Object'], cloud.inputs['Vector'])
    links.new(cloud.outputs['Fac'], tone.inputs['Fac'])
    links.new(tone.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(cloud.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(peel.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    peel.inputs['Scale'].default_value = 90.0
    peel.inputs['Detail'].default_value = 2.0
    peel.inputs['Roughness'].default_value = 0.4
    cloud.inputs['Scale'].default_value = 2.0
    cloud.inputs['Detail'].default_value = 4.0
    tone.color_ramp.elements[0].position = 0.3
    tone.color_ramp.elements[0].color = [0.085, 0.09, 0.095, 1.0]
    tone.color_ramp.elements[1].position = 0.7
    tone.color_ramp.elements[1].color = [0.11, 0.115, 0.12, 1.0]
    rough.inputs['To Min'].default_value = 0.38
    rough.inputs['To Max'].default_value = 0.48
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.002

# matfarm: dialect=named blender=5.0
# family: concrete
# name: Beige Suede-Effect Render
# tags: plaster, render, suede effect, rough, beige, sandy, velvety, matte
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    cloud_map = nodes.new('ShaderNodeMapping')
    cloud = nodes.new('ShaderNodeTexMagic')
    grit = nodes.new('ShaderNodeTexNoise')
    soft = nodes.new('ShaderNodeTexNoise')
    mottle = nodes.new('ShaderNodeMix')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    grit_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    cloud.turbulence_depth = 2
    mottle.data_type = 'FLOAT'
    grit_mix.data_type = 'RGBA'
    grit_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], cloud_map.inputs['Vector'])
    links.new(cloud_map.outputs['Vector'], cloud.inputs['Vector'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(coords.outputs['Object'], soft.inputs['Vector'])
    links.new(soft.outputs['Fac'], mottle.inputs['A'])
    links.new(cloud.outputs['Fac'], mottle.inputs['B'])
    links.new(mottle.outputs['Result'], tone_ramp.inputs['Fac'])
    links.new(tone_ramp.outputs['Color'], grit_mix.inputs['A'])
    links.new(grit.outputs['Color'], grit_mix.inputs['B'])
    links.new(grit.outputs['Fac'], bump.inputs['Height'])
    links.new(grit_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    cloud_map.inputs['Scale'].default_value = [0.6, 0.6, 0.6]
    cloud.inputs['Scale'].default_value = 1.5
    cloud.inputs['Distortion'].default_value = 1.2
    grit.inputs['Scale'].default_value = 260.0
    grit.inputs['Detail'].default_value = 6.0
    grit.inputs['Roughness'].default_value = 0.7
    soft.inputs['Scale'].default_value = 4.0
    soft.inputs['Detail'].default_value = 4.0
    soft.inputs['Roughness'].default_value = 0.5
    mottle.inputs['Factor'].default_value = 0.3
    tone_ramp.color_ramp.elements[0].position = 0.3
    tone_ramp.color_ramp.elements[0].color = [0.332, 0.242, 0.144, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.7
    tone_ramp.color_ramp.elements[1].color = [0.503, 0.386, 0.242, 1.0]
    grit_mix.inputs['Factor'].default_value = 0.35
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 1.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.25
    bsdf.inputs['Sheen Weight'].default_value = 0.4
    bsdf.inputs['Sheen Roughness'].default_value = 0.6

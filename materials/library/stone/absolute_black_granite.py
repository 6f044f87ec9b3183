# matfarm: dialect=named blender=5.0
# family: stone
# name: Absolute Black Granite
# tags: stone, granite, black, polished, fine speckle, glossy, countertop, dark, igneous
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grains = nodes.new('ShaderNodeTexVoronoi')
    grain_ramp = nodes.new('ShaderNodeValToRGB')
    glints = nodes.new('ShaderNodeTexWhiteNoise')
    glint_ramp = nodes.new('ShaderNodeValToRGB')
    sparkle = nodes.new('ShaderNodeMix')
    cloud = nodes.new('ShaderNodeTexNoise')
    cloud_mix = nodes.new('ShaderNodeMix')

    grains.feature = 'F1'
    sparkle.data_type = 'RGBA'
    sparkle.blend_type = 'LIGHTEN'
    cloud_mix.data_type = 'RGBA'
    cloud_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], grains.inputs['Vector'])
    links.new(grains.outputs['Color'], grain_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], glints.inputs['Vector'])
    links.new(glints.outputs['Value'], glint_ramp.inputs['Fac'])
    links.new(grain_ramp.outputs['Color'], sparkle.inputs['A'])
    links.new(glint_ramp.outputs['Color'], sparkle.inputs['B'])
    links.new(coords.outputs['Object'], cloud.inputs['Vector'])
    links.new(sparkle.outputs['Result'], cloud_mix.inputs['A'])
    links.new(cloud.outputs['Color'], cloud_mix.inputs['B'])
    links.new(cloud_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grains.inputs['Scale'].default_value = 300.0
    grain_ramp.color_ramp.elements[0].position = 0.0
    grain_ramp.color_ramp.elements[0].color = [0.008, 0.008, 0.009, 1.0]
    grain_ramp.color_ramp.elements[1].position = 1.0
    grain_ramp.color_ramp.elements[1].color = [0.03, 0.03, 0.032, 1.0]
    glint_ramp.color_ramp.elements[0].position = 0.96
    glint_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    glint_ramp.color_ramp.elements[1].position = 1.0
    glint_ramp.color_ramp.elements[1].color = [0.2, 0.2, 0.21, 1.0]
    sparkle.inputs['Factor'].default_value = 1.0
    cloud.inputs['Scale'].default_value = 3.0
    cloud.inputs['Detail'].default_value = 5.0
    cloud_mix.inputs['Factor'].default_value = 0.15
    bsdf.inputs['Roughness'].default_value = 0.06
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.5
    bsdf.inputs['Coat Roughness'].default_value = 0.02

# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Sage Green Satin Glaze
# tags: ceramic, glazed, sage green, green, satin, pottery, stoneware, glaze pooling, handmade
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    pooling = nodes.new('ShaderNodeTexNoise')
    glaze_ramp = nodes.new('ShaderNodeValToRGB')
    pinholes = nodes.new('ShaderNodeTexVoronoi')
    pin_ramp = nodes.new('ShaderNodeValToRGB')
    pin_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    ripple = nodes.new('ShaderNodeTexNoise')
    bump = nodes.new('ShaderNodeBump')

    pinholes.feature = 'F1'
    pin_mix.data_type = 'RGBA'
    pin_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], pooling.inputs['Vector'])
    links.new(pooling.outputs['Fac'], glaze_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], pinholes.inputs['Vector'])
    links.new(pinholes.outputs['Distance'], pin_ramp.inputs['Fac'])
    links.new(glaze_ramp.outputs['Color'], pin_mix.inputs['A'])
    links.new(pin_ramp.outputs['Color'], pin_mix.inputs['B'])
    links.new(pin_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(pooling.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(coords.outputs['Object'], ripple.inputs['Vector'])
    links.new(ripple.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    pooling.inputs['Scale'].default_value = 5.0
    pooling.inputs['Detail'].default_value = 8.0
    pooling.inputs['Roughness'].default_value = 0.6
    pooling.inputs['Distortion'].default_value = 0.5
    glaze_ramp.color_ramp.elements[0].position = 0.3
    glaze_ramp.color_ramp.elements[0].color = [0.05, 0.085, 0.045, 1.0]
    glaze_ramp.color_ramp.elements[1].position = 0.75
    glaze_ramp.color_ramp.elements[1].color = [0.15, 0.2, 0.12, 1.0]
    stop = glaze_ramp.color_ramp.elements.new(0.55)
    stop.color = [0.1, 0.14, 0.08, 1.0]
    pinholes.inputs['Scale'].default_value = 120.0
    pin_ramp.color_ramp.elements[0].position = 0.0
    pin_ramp.color_ramp.elements[0].color = [0.5, 0.5, 0.48, 1.0]
    pin_ramp.color_ramp.elements[1].position = 0.06
    pin_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    pin_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.25
    rough.inputs['To Max'].default_value = 0.4
    ripple.inputs['Scale'].default_value = 14.0
    ripple.inputs['Detail'].default_value = 3.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.002

# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Speckled Stoneware
# tags: ceramic, stoneware, speckled, oatmeal, satin glaze, pottery, iron spots
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    glaze = nodes.new('ShaderNodeTexNoise')
    glaze_ramp = nodes.new('ShaderNodeValToRGB')
    specks = nodes.new('ShaderNodeTexVoronoi')
    speck_ramp = nodes.new('ShaderNodeValToRGB')
    fine_specks = nodes.new('ShaderNodeTexVoronoi')
    fine_ramp = nodes.new('ShaderNodeValToRGB')
    speck_mix = nodes.new('ShaderNodeMix')
    fine_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    ripple = nodes.new('ShaderNodeTexNoise')
    bump = nodes.new('ShaderNodeBump')

    speck_mix.data_type = 'RGBA'
    fine_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], glaze.inputs['Vector'])
    links.new(coords.outputs['Object'], specks.inputs['Vector'])
    links.new(coords.outputs['Object'], fine_specks.inputs['Vector'])
    links.new(coords.outputs['Object'], ripple.inputs['Vector'])
    links.new(glaze.outputs['Fac'], glaze_ramp.inputs['Fac'])
    links.new(specks.outputs['Distance'], speck_ramp.inputs['Fac'])
    links.new(fine_specks.outputs['Distance'], fine_ramp.inputs['Fac'])
    links.new(speck_ramp.outputs['Alpha'], speck_mix.inputs['Factor'])
    links.new(glaze_ramp.outputs['Color'], speck_mix.inputs['A'])
    links.new(speck_ramp.outputs['Color'], speck_mix.inputs['B'])
    links.new(fine_ramp.outputs['Alpha'], fine_mix.inputs['Factor'])
    links.new(speck_mix.outputs['Result'], fine_mix.inputs['A'])
    links.new(fine_ramp.outputs['Color'], fine_mix.inputs['B'])
    links.new(fine_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(glaze.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(ripple.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    glaze.inputs['Scale'].default_value = 7.0
    glaze.inputs['Detail'].default_value = 6.0
    glaze_ramp.color_ramp.elements[0].position = 0.3
    glaze_ramp.color_ramp.elements[0].color = [0.3, 0.25, 0.18, 1.0]
    glaze_ramp.color_ramp.elements[1].position = 0.7
    glaze_ramp.color_ramp.elements[1].color = [0.6, 0.55, 0.46, 1.0]
    specks.inputs['Scale'].default_value = 30.0
    speck_ramp.color_ramp.elements[0].position = 0.1
    speck_ramp.color_ramp.elements[0].color = [0.06, 0.035, 0.02, 1.0]
    speck_ramp.color_ramp.elements[0].alpha = 1.0
    speck_ramp.color_ramp.elements[1].position = 0.14
    speck_ramp.color_ramp.elements[1].color = [0.1, 0.06, 0.035, 1.0]
    speck_ramp.color_ramp.elements[1].alpha = 0.0
    fine_specks.inputs['Scale'].default_value = 70.0
    fine_ramp.color_ramp.elements[0].position = 0.12
    fine_ramp.color_ramp.elements[0].color = [0.1, 0.07, 0.05, 1.0]
    fine_ramp.color_ramp.elements[0].alpha = 0.9
    fine_ramp.color_ramp.elements[1].position = 0.18
    fine_ramp.color_ramp.elements[1].color = [0.1, 0.07, 0.05, 1.0]
    fine_ramp.color_ramp.elements[1].alpha = 0.0
    rough.inputs['To Min'].default_value = 0.3
    rough.inputs['To Max'].default_value = 0.45
    ripple.inputs['Scale'].default_value = 10.0
    ripple.inputs['Detail'].default_value = 3.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.003

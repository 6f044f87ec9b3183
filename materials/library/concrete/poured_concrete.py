# matfarm: dialect=named blender=5.0
# family: concrete
# name: Poured Concrete
# tags: concrete, grey, poured, pores, stains, industrial, floor, wall
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mottle = nodes.new('ShaderNodeTexNoise')
    mottle_ramp = nodes.new('ShaderNodeValToRGB')
    stains = nodes.new('ShaderNodeTexNoise')
    stain_ramp = nodes.new('ShaderNodeValToRGB')
    stain_mix = nodes.new('ShaderNodeMix')
    pores = nodes.new('ShaderNodeTexVoronoi')
    pore_ramp = nodes.new('ShaderNodeValToRGB')
    pore_mix = nodes.new('ShaderNodeMix')
    grit = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    stain_mix.data_type = 'RGBA'
    stain_mix.blend_type = 'MULTIPLY'
    pore_mix.data_type = 'RGBA'
    pore_mix.blend_type = 'MULTIPLY'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], mottle.inputs['Vector'])
    links.new(coords.outputs['Object'], stains.inputs['Vector'])
    links.new(coords.outputs['Object'], pores.inputs['Vector'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(mottle.outputs['Fac'], mottle_ramp.inputs['Fac'])
    links.new(stains.outputs['Fac'], stain_ramp.inputs['Fac'])
    links.new(mottle_ramp.outputs['Color'], stain_mix.inputs['A'])
    links.new(stain_ramp.outputs['Color'], stain_mix.inputs['B'])
    links.new(pores.outputs['Distance'], pore_ramp.inputs['Fac'])
    links.new(stain_mix.outputs['Result'], pore_mix.inputs['A'])
    links.new(pore_ramp.outputs['Color'], pore_mix.inputs['B'])
    links.new(pore_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(stains.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(grit.outputs['Fac'], height.inputs['Value'])
    links.new(pore_ramp.outputs['Color'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mottle.inputs['Scale'].default_value = 30.0
    mottle.inputs['Detail'].default_value = 10.0
    mottle.inputs['Roughness'].default_value = 0.6
    mottle_ramp.color_ramp.elements[0].position = 0.3
    mottle_ramp.color_ramp.elements[0].color = [0.12, 0.12, 0.115, 1.0]
    mottle_ramp.color_ramp.elements[1].position = 0.7
    mottle_ramp.color_ramp.elements[1].color = [0.3, 0.29, 0.27, 1.0]
    stains.inputs['Scale'].default_value = 2.0
    stains.inputs['Detail'].default_value = 6.0
    stain_ramp.color_ramp.elements[0].position = 0.4
    stain_ramp.color_ramp.elements[0].color = [0.6, 0.58, 0.54, 1.0]
    stain_ramp.color_ramp.elements[1].position = 0.65
    stain_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    stain_mix.inputs['Factor'].default_value = 1.0
    pores.inputs['Scale'].default_value = 22.0
    pores.inputs['Randomness'].default_value = 1.0
    pore_ramp.color_ramp.elements[0].position = 0.04
    pore_ramp.color_ramp.elements[0].color = [0.12, 0.12, 0.12, 1.0]
    pore_ramp.color_ramp.elements[1].position = 0.1
    pore_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    pore_mix.inputs['Factor'].default_value = 1.0
    grit.inputs['Scale'].default_value = 120.0
    grit.inputs['Detail'].default_value = 4.0
    height.inputs['Value_001'].default_value = 0.3
    rough.inputs['To Min'].default_value = 0.75
    rough.inputs['To Max'].default_value = 0.92
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.003

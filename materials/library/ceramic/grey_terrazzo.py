# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Grey Terrazzo
# tags: ceramic, terrazzo, grey, chips, aggregate, speckled, polished, floor, cement
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    matrix = nodes.new('ShaderNodeTexNoise')
    matrix_ramp = nodes.new('ShaderNodeValToRGB')
    chips = nodes.new('ShaderNodeTexVoronoi')
    chip_tint = nodes.new('ShaderNodeTexVoronoi')
    chip_mask = nodes.new('ShaderNodeMapRange')
    chip_ramp = nodes.new('ShaderNodeValToRGB')
    chip_mix = nodes.new('ShaderNodeMix')
    grit = nodes.new('ShaderNodeTexVoronoi')
    grit_mask = nodes.new('ShaderNodeMapRange')
    grit_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')

    chips.feature = 'F1'
    chip_tint.feature = 'F1'
    grit.feature = 'F1'
    chip_ramp.color_ramp.interpolation = 'CONSTANT'
    chip_mix.data_type = 'RGBA'
    grit_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], matrix.inputs['Vector'])
    links.new(matrix.outputs['Fac'], matrix_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], chips.inputs['Vector'])
    links.new(coords.outputs['Object'], chip_tint.inputs['Vector'])
    links.new(chips.outputs['Distance'], chip_mask.inputs['Value'])
    links.new(chip_tint.outputs['Color'], chip_ramp.inputs['Fac'])
    links.new(chip_mask.outputs['Result'], chip_mix.inputs['Factor'])
    links.new(matrix_ramp.outputs['Color'], chip_mix.inputs['A'])
    links.new(chip_ramp.outputs['Color'], chip_mix.inputs['B'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(grit.outputs['Distance'], grit_mask.inputs['Value'])
    links.new(grit_mask.outputs['Result'], grit_mix.inputs['Factor'])
    links.new(chip_mix.outputs['Result'], grit_mix.inputs['A'])
    links.new(grit_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(chip_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    matrix.inputs['Scale'].default_value = 6.0
    matrix.inputs['Detail'].default_value = 6.0
    matrix_ramp.color_ramp.elements[0].position = 0.3
    matrix_ramp.color_ramp.elements[0].color = [0.22, 0.22, 0.21, 1.0]
    matrix_ramp.color_ramp.elements[1].position = 0.7
    matrix_ramp.color_ramp.elements[1].color = [0.28, 0.28, 0.27, 1.0]
    chips.inputs['Scale'].default_value = 40.0
    chip_tint.inputs['Scale'].default_value = 40.0
    chip_mask.inputs['From Min'].default_value = 0.32
    chip_mask.inputs['From Max'].default_value = 0.28
    chip_ramp.color_ramp.elements[0].position = 0.0
    chip_ramp.color_ramp.elements[0].color = [0.02, 0.02, 0.02, 1.0]
    chip_ramp.color_ramp.elements[1].position = 0.3
    chip_ramp.color_ramp.elements[1].color = [0.7, 0.7, 0.68, 1.0]
    stop = chip_ramp.color_ramp.elements.new(0.6)
    stop.color = [0.45, 0.45, 0.44, 1.0]
    stop = chip_ramp.color_ramp.elements.new(0.85)
    stop.color = [0.12, 0.12, 0.12, 1.0]
    grit.inputs['Scale'].default_value = 110.0
    grit_mask.inputs['From Min'].default_value = 0.2
    grit_mask.inputs['From Max'].default_value = 0.15
    grit_mix.inputs['B'].default_value = [0.7, 0.7, 0.68, 1.0]
    rough.inputs['To Min'].default_value = 0.2
    rough.inputs['To Max'].default_value = 0.12
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.3
    bsdf.inputs['Coat Roughness'].default_value = 0.04

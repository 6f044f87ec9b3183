# matfarm: dialect=named blender=5.0
# family: metal
# name: Copper with Verdigris
# tags: metal, copper, verdigris, patina, blue green, turquoise, oxidised, weathered, roof
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    crust = nodes.new('ShaderNodeTexNoise')
    pits = nodes.new('ShaderNodeTexVoronoi')
    cover = nodes.new('ShaderNodeMath')
    patina_mask = nodes.new('ShaderNodeMapRange')
    patina_ramp = nodes.new('ShaderNodeValToRGB')
    copper_tone = nodes.new('ShaderNodeTexNoise')
    copper_ramp = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    metal_amt = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    pits.feature = 'F1'
    cover.operation = 'MULTIPLY_ADD'
    surface.data_type = 'RGBA'
    metal_amt.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], crust.inputs['Vector'])
    links.new(coords.outputs['Object'], pits.inputs['Vector'])
    links.new(pits.outputs['Distance'], cover.inputs['Value'])
    links.new(crust.outputs['Fac'], cover.inputs['Value_002'])
    links.new(cover.outputs['Value'], patina_mask.inputs['Value'])
    links.new(crust.outputs['Fac'], patina_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], copper_tone.inputs['Vector'])
    links.new(copper_tone.outputs['Fac'], copper_ramp.inputs['Fac'])
    links.new(patina_mask.outputs['Result'], surface.inputs['Factor'])
    links.new(copper_ramp.outputs['Color'], surface.inputs['A'])
    links.new(patina_ramp.outputs['Color'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(patina_mask.outputs['Result'], metal_amt.inputs['Value_001'])
    links.new(metal_amt.outputs['Value'], bsdf.inputs['Metallic'])
    links.new(patina_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(cover.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    crust.inputs['Scale'].default_value = 6.0
    crust.inputs['Detail'].default_value = 12.0
    crust.inputs['Roughness'].default_value = 0.7
    pits.inputs['Scale'].default_value = 90.0
    cover.inputs['Value_001'].default_value = 0.25
    patina_mask.inputs['From Min'].default_value = 0.5
    patina_mask.inputs['From Max'].default_value = 0.6
    patina_ramp.color_ramp.elements[0].position = 0.35
    patina_ramp.color_ramp.elements[0].color = [0.05, 0.2, 0.15, 1.0]
    patina_ramp.color_ramp.elements[1].position = 0.75
    patina_ramp.color_ramp.elements[1].color = [0.18, 0.42, 0.36, 1.0]
    copper_tone.inputs['Scale'].default_value = 4.0
    copper_tone.inputs['Detail'].default_value = 6.0
    copper_ramp.color_ramp.elements[0].position = 0.3
    copper_ramp.color_ramp.elements[0].color = [0.3, 0.1, 0.04, 1.0]
    copper_ramp.color_ramp.elements[1].position = 0.7
    copper_ramp.color_ramp.elements[1].color = [0.62, 0.27, 0.13, 1.0]
    metal_amt.inputs['Value'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.35
    rough.inputs['To Max'].default_value = 0.9
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.004

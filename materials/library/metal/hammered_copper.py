# matfarm: dialect=named blender=5.0
# family: metal
# name: Hammered Copper
# tags: metal, copper, hammered, dimpled, warm, handmade, patina
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    dents = nodes.new('ShaderNodeTexVoronoi')
    dent_shape = nodes.new('ShaderNodeMath')
    tarnish = nodes.new('ShaderNodeTexNoise')
    copper_ramp = nodes.new('ShaderNodeValToRGB')
    patina = nodes.new('ShaderNodeTexNoise')
    patina_ramp = nodes.new('ShaderNodeValToRGB')
    patina_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    dents.feature = 'F1'
    dent_shape.operation = 'POWER'
    patina_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], dents.inputs['Vector'])
    links.new(coords.outputs['Object'], tarnish.inputs['Vector'])
    links.new(coords.outputs['Object'], patina.inputs['Vector'])
    links.new(dents.outputs['Distance'], dent_shape.inputs['Value'])
    links.new(tarnish.outputs['Fac'], copper_ramp.inputs['Fac'])
    links.new(patina.outputs['Fac'], patina_ramp.inputs['Fac'])
    links.new(patina_ramp.outputs['Alpha'], patina_mix.inputs['Factor'])
    links.new(copper_ramp.outputs['Color'], patina_mix.inputs['A'])
    links.new(patina_ramp.outputs['Color'], patina_mix.inputs['B'])
    links.new(patina_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(patina_ramp.outputs['Alpha'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(dent_shape.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    dents.inputs['Scale'].default_value = 28.0
    dents.inputs['Randomness'].default_value = 0.9
    dent_shape.inputs['Value_001'].default_value = 0.5
    tarnish.inputs['Scale'].default_value = 4.0
    tarnish.inputs['Detail'].default_value = 6.0
    copper_ramp.color_ramp.elements[0].position = 0.3
    copper_ramp.color_ramp.elements[0].color = [0.55, 0.22, 0.1, 1.0]
    copper_ramp.color_ramp.elements[1].position = 0.7
    copper_ramp.color_ramp.elements[1].color = [0.9, 0.45, 0.25, 1.0]
    patina.inputs['Scale'].default_value = 3.0
    patina.inputs['Detail'].default_value = 10.0
    patina.inputs['Roughness'].default_value = 0.7
    patina_ramp.color_ramp.elements[0].position = 0.62
    patina_ramp.color_ramp.elements[0].color = [0.12, 0.3, 0.22, 1.0]
    patina_ramp.color_ramp.elements[0].alpha = 0.0
    patina_ramp.color_ramp.elements[1].position = 0.72
    patina_ramp.color_ramp.elements[1].color = [0.15, 0.38, 0.28, 1.0]
    patina_ramp.color_ramp.elements[1].alpha = 1.0
    rough.inputs['To Min'].default_value = 0.25
    rough.inputs['To Max'].default_value = 0.85
    bsdf.inputs['Metallic'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.01

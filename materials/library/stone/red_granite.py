# matfarm: dialect=named blender=5.0
# family: stone
# name: Red Granite
# tags: stone, granite, red, pink, feldspar, black speckles, coarse grain, polished, monument
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    crystals = nodes.new('ShaderNodeTexVoronoi')
    feldspar = nodes.new('ShaderNodeValToRGB')
    quartz = nodes.new('ShaderNodeTexVoronoi')
    quartz_ramp = nodes.new('ShaderNodeValToRGB')
    quartz_mix = nodes.new('ShaderNodeMix')
    mica = nodes.new('ShaderNodeTexNoise')
    mica_ramp = nodes.new('ShaderNodeValToRGB')
    mica_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')

    crystals.feature = 'F1'
    quartz.feature = 'F1'
    feldspar.color_ramp.interpolation = 'CONSTANT'
    quartz_ramp.color_ramp.interpolation = 'CONSTANT'
    quartz_mix.data_type = 'RGBA'
    mica_mix.data_type = 'RGBA'
    mica_mix.blend_type = 'DARKEN'

    links.new(coords.outputs['Object'], crystals.inputs['Vector'])
    links.new(crystals.outputs['Color'], feldspar.inputs['Fac'])
    links.new(coords.outputs['Object'], quartz.inputs['Vector'])
    links.new(quartz.outputs['Color'], quartz_ramp.inputs['Fac'])
    links.new(quartz_ramp.outputs['Alpha'], quartz_mix.inputs['Factor'])
    links.new(feldspar.outputs['Color'], quartz_mix.inputs['A'])
    links.new(quartz_ramp.outputs['Color'], quartz_mix.inputs['B'])
    links.new(coords.outputs['Object'], mica.inputs['Vector'])
    links.new(mica.outputs['Fac'], mica_ramp.inputs['Fac'])
    links.new(quartz_mix.outputs['Result'], mica_mix.inputs['A'])
    links.new(mica_ramp.outputs['Color'], mica_mix.inputs['B'])
    links.new(mica_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(crystals.outputs['Distance'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    crystals.inputs['Scale'].default_value = 70.0
    feldspar.color_ramp.elements[0].position = 0.0
    feldspar.color_ramp.elements[0].color = [0.15, 0.03, 0.018, 1.0]
    feldspar.color_ramp.elements[1].position = 0.55
    feldspar.color_ramp.elements[1].color = [0.26, 0.06, 0.035, 1.0]
    stop = feldspar.color_ramp.elements.new(0.3)
    stop.color = [0.21, 0.045, 0.026, 1.0]
    stop = feldspar.color_ramp.elements.new(0.8)
    stop.color = [0.32, 0.1, 0.06, 1.0]
    quartz.inputs['Scale'].default_value = 95.0
    quartz_ramp.color_ramp.elements[0].position = 0.0
    quartz_ramp.color_ramp.elements[0].color = [0.2, 0.19, 0.19, 0.0]
    quartz_ramp.color_ramp.elements[1].position = 0.78
    quartz_ramp.color_ramp.elements[1].color = [0.24, 0.22, 0.22, 1.0]
    mica.inputs['Scale'].default_value = 160.0
    mica.inputs['Detail'].default_value = 2.0
    mica_ramp.color_ramp.elements[0].position = 0.38
    mica_ramp.color_ramp.elements[0].color = [0.015, 0.012, 0.012, 1.0]
    mica_ramp.color_ramp.elements[1].position = 0.42
    mica_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    mica_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.1
    rough.inputs['To Max'].default_value = 0.18
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

# matfarm: dialect=named blender=5.0
# family: stone
# name: Cleft Slate
# tags: stone, slate, dark, blue grey, cleft, layered, terraces, natural, rough
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    sheets = nodes.new('ShaderNodeTexNoise')
    steps = nodes.new('ShaderNodeMath')
    layer_ramp = nodes.new('ShaderNodeValToRGB')
    flakes = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    rust = nodes.new('ShaderNodeTexNoise')
    rust_ramp = nodes.new('ShaderNodeValToRGB')
    rust_mix = nodes.new('ShaderNodeMix')
    shade = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    steps.operation = 'SNAP'
    height.operation = 'MULTIPLY_ADD'
    rust_mix.data_type = 'RGBA'
    shade.data_type = 'RGBA'
    shade.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], sheets.inputs['Vector'])
    links.new(coords.outputs['Object'], flakes.inputs['Vector'])
    links.new(coords.outputs['Object'], rust.inputs['Vector'])
    links.new(sheets.outputs['Fac'], steps.inputs['Value'])
    links.new(steps.outputs['Value'], layer_ramp.inputs['Fac'])
    links.new(flakes.outputs['Fac'], height.inputs['Value'])
    links.new(steps.outputs['Value'], height.inputs['Value_002'])
    links.new(rust.outputs['Fac'], rust_ramp.inputs['Fac'])
    links.new(rust_ramp.outputs['Alpha'], rust_mix.inputs['Factor'])
    links.new(layer_ramp.outputs['Color'], rust_mix.inputs['A'])
    links.new(rust_ramp.outputs['Color'], rust_mix.inputs['B'])
    links.new(rust_mix.outputs['Result'], shade.inputs['A'])
    links.new(flakes.outputs['Color'], shade.inputs['B'])
    links.new(shade.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(flakes.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Rotation'].default_value = [0.0, 0.0, 0.4]
    mapping.inputs['Scale'].default_value = [0.35, 1.0, 1.0]
    sheets.inputs['Scale'].default_value = 1.8
    sheets.inputs['Detail'].default_value = 7.0
    sheets.inputs['Roughness'].default_value = 0.6
    sheets.inputs['Distortion'].default_value = 0.6
    steps.inputs['Value_001'].default_value = 0.06
    layer_ramp.color_ramp.elements[0].position = 0.3
    layer_ramp.color_ramp.elements[0].color = [0.03, 0.036, 0.045, 1.0]
    layer_ramp.color_ramp.elements[1].position = 0.7
    layer_ramp.color_ramp.elements[1].color = [0.1, 0.11, 0.12, 1.0]
    stop = layer_ramp.color_ramp.elements.new(0.45)
    stop.color = [0.07, 0.075, 0.08, 1.0]
    stop = layer_ramp.color_ramp.elements.new(0.55)
    stop.color = [0.045, 0.05, 0.06, 1.0]
    flakes.inputs['Scale'].default_value = 14.0
    flakes.inputs['Detail'].default_value = 10.0
    flakes.inputs['Roughness'].default_value = 0.65
    height.inputs['Value_001'].default_value = 0.08
    rust.inputs['Scale'].default_value = 2.5
    rust.inputs['Detail'].default_value = 8.0
    rust_ramp.color_ramp.elements[0].position = 0.6
    rust_ramp.color_ramp.elements[0].color = [0.12, 0.07, 0.035, 1.0]
    rust_ramp.color_ramp.elements[0].alpha = 0.0
    rust_ramp.color_ramp.elements[1].position = 0.75
    rust_ramp.color_ramp.elements[1].color = [0.13, 0.075, 0.04, 1.0]
    rust_ramp.color_ramp.elements[1].alpha = 0.6
    shade.inputs['Factor'].default_value = 0.35
    rough.inputs['To Min'].default_value = 0.5
    rough.inputs['To Max'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.03

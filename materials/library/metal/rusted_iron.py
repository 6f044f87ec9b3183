# matfarm: dialect=named blender=5.0
# family: metal
# name: Rusted Iron
# tags: metal, iron, rust, corroded, weathered, orange, brown, flaking
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    spread = nodes.new('ShaderNodeTexNoise')
    mask = nodes.new('ShaderNodeMapRange')
    crust = nodes.new('ShaderNodeTexNoise')
    rust_ramp = nodes.new('ShaderNodeValToRGB')
    pits = nodes.new('ShaderNodeTexVoronoi')
    pit_ramp = nodes.new('ShaderNodeValToRGB')
    steel_mix = nodes.new('ShaderNodeMix')
    rust_mix = nodes.new('ShaderNodeMix')
    metallic = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    steel_mix.data_type = 'RGBA'
    steel_mix.blend_type = 'MULTIPLY'
    rust_mix.data_type = 'RGBA'
    metallic.operation = 'SUBTRACT'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], spread.inputs['Vector'])
    links.new(coords.outputs['Object'], crust.inputs['Vector'])
    links.new(coords.outputs['Object'], pits.inputs['Vector'])
    links.new(spread.outputs['Fac'], mask.inputs['Value'])
    links.new(crust.outputs['Fac'], rust_ramp.inputs['Fac'])
    links.new(pits.outputs['Distance'], pit_ramp.inputs['Fac'])
    links.new(pit_ramp.outputs['Color'], steel_mix.inputs['B'])
    links.new(mask.outputs['Result'], rust_mix.inputs['Factor'])
    links.new(steel_mix.outputs['Result'], rust_mix.inputs['A'])
    links.new(rust_ramp.outputs['Color'], rust_mix.inputs['B'])
    links.new(rust_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(mask.outputs['Result'], metallic.inputs['Value_001'])
    links.new(metallic.outputs['Value'], bsdf.inputs['Metallic'])
    links.new(mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(crust.outputs['Fac'], height.inputs['Value'])
    links.new(mask.outputs['Result'], height.inputs['Value_001'])
    links.new(mask.outputs['Result'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    spread.inputs['Scale'].default_value = 2.5
    spread.inputs['Detail'].default_value = 12.0
    spread.inputs['Roughness'].default_value = 0.7
    mask.inputs['From Min'].default_value = 0.42
    mask.inputs['From Max'].default_value = 0.5
    crust.inputs['Scale'].default_value = 25.0
    crust.inputs['Detail'].default_value = 10.0
    crust.inputs['Roughness'].default_value = 0.7
    rust_ramp.color_ramp.elements[0].position = 0.3
    rust_ramp.color_ramp.elements[0].color = [0.09, 0.03, 0.012, 1.0]
    rust_ramp.color_ramp.elements[1].position = 0.75
    rust_ramp.color_ramp.elements[1].color = [0.42, 0.14, 0.035, 1.0]
    stop = rust_ramp.color_ramp.elements.new(0.55)
    stop.color = [0.24, 0.075, 0.02, 1.0]
    pits.inputs['Scale'].default_value = 80.0
    pit_ramp.color_ramp.elements[0].position = 0.0
    pit_ramp.color_ramp.elements[0].color = [0.3, 0.25, 0.22, 1.0]
    pit_ramp.color_ramp.elements[1].position = 0.2
    pit_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    steel_mix.inputs['A'].default_value = [0.28, 0.27, 0.26, 1.0]
    steel_mix.inputs['Factor'].default_value = 1.0
    metallic.inputs['Value'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.45
    rough.inputs['To Max'].default_value = 0.95
    height.inputs['Value_001'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.9
    bump.inputs['Distance'].default_value = 0.005

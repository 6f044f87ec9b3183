# matfarm: dialect=named blender=5.0
# family: metal
# name: Rusted Steel Plate
# tags: metal, steel, plate, rust, streaks, corroded, brown, dark grey, weathered
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    drip = nodes.new('ShaderNodeMapping')
    streaks = nodes.new('ShaderNodeTexNoise')
    blooms = nodes.new('ShaderNodeTexNoise')
    rust_amt = nodes.new('ShaderNodeMath')
    rust_mask = nodes.new('ShaderNodeMapRange')
    grain = nodes.new('ShaderNodeTexVoronoi')
    rust_ramp = nodes.new('ShaderNodeValToRGB')
    steel_ramp = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    metal_amt = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    rust_amt.operation = 'MULTIPLY_ADD'
    grain.feature = 'F1'
    surface.data_type = 'RGBA'
    metal_amt.operation = 'SUBTRACT'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], drip.inputs['Vector'])
    links.new(drip.outputs['Vector'], streaks.inputs['Vector'])
    links.new(coords.outputs['Object'], blooms.inputs['Vector'])
    links.new(streaks.outputs['Fac'], rust_amt.inputs['Value'])
    links.new(blooms.outputs['Fac'], rust_amt.inputs['Value_002'])
    links.new(rust_amt.outputs['Value'], rust_mask.inputs['Value'])
    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(grain.outputs['Distance'], rust_ramp.inputs['Fac'])
    links.new(blooms.outputs['Fac'], steel_ramp.inputs['Fac'])
    links.new(rust_mask.outputs['Result'], surface.inputs['Factor'])
    links.new(steel_ramp.outputs['Color'], surface.inputs['A'])
    links.new(rust_ramp.outputs['Color'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(rust_mask.outputs['Result'], metal_amt.inputs['Value_001'])
    links.new(metal_amt.outputs['Value'], bsdf.inputs['Metallic'])
    links.new(rust_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(grain.outputs['Distance'], height.inputs['Value'])
    links.new(rust_mask.outputs['Result'], height.inputs['Value_001'])
    links.new(rust_mask.outputs['Result'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    drip.inputs['Scale'].default_value = [6.0, 0.6, 1.0]
    streaks.inputs['Scale'].default_value = 2.0
    streaks.inputs['Detail'].default_value = 8.0
    streaks.inputs['Roughness'].default_value = 0.65
    blooms.inputs['Scale'].default_value = 2.5
    blooms.inputs['Detail'].default_value = 10.0
    blooms.inputs['Roughness'].default_value = 0.7
    rust_amt.inputs['Value_001'].default_value = 0.6
    rust_mask.inputs['From Min'].default_value = 0.72
    rust_mask.inputs['From Max'].default_value = 0.82
    grain.inputs['Scale'].default_value = 160.0
    rust_ramp.color_ramp.elements[0].position = 0.1
    rust_ramp.color_ramp.elements[0].color = [0.045, 0.018, 0.008, 1.0]
    rust_ramp.color_ramp.elements[1].position = 0.8
    rust_ramp.color_ramp.elements[1].color = [0.15, 0.065, 0.028, 1.0]
    stop = rust_ramp.color_ramp.elements.new(0.45)
    stop.color = [0.09, 0.038, 0.016, 1.0]
    steel_ramp.color_ramp.elements[0].position = 0.3
    steel_ramp.color_ramp.elements[0].color = [0.1, 0.1, 0.105, 1.0]
    steel_ramp.color_ramp.elements[1].position = 0.7
    steel_ramp.color_ramp.elements[1].color = [0.2, 0.19, 0.18, 1.0]
    metal_amt.inputs['Value'].default_value = 0.9
    rough.inputs['To Min'].default_value = 0.45
    rough.inputs['To Max'].default_value = 0.95
    height.inputs['Value_001'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.004

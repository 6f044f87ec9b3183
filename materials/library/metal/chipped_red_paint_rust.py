# matfarm: dialect=named blender=5.0
# family: metal
# name: Chipped Red Paint over Rust
# tags: metal, painted, chipped, red, rust, worn, flaking, weathered, machinery
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    flakes = nodes.new('ShaderNodeTexNoise')
    flake_edge = nodes.new('ShaderNodeTexVoronoi')
    loss = nodes.new('ShaderNodeMath')
    chip = nodes.new('ShaderNodeMapRange')
    rust = nodes.new('ShaderNodeTexNoise')
    rust_ramp = nodes.new('ShaderNodeValToRGB')
    paint_fade = nodes.new('ShaderNodeTexNoise')
    paint_ramp = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    flake_edge.feature = 'DISTANCE_TO_EDGE'
    loss.operation = 'MULTIPLY_ADD'
    surface.data_type = 'RGBA'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], flakes.inputs['Vector'])
    links.new(coords.outputs['Object'], flake_edge.inputs['Vector'])
    links.new(flake_edge.outputs['Distance'], loss.inputs['Value'])
    links.new(flakes.outputs['Fac'], loss.inputs['Value_002'])
    links.new(loss.outputs['Value'], chip.inputs['Value'])
    links.new(coords.outputs['Object'], rust.inputs['Vector'])
    links.new(rust.outputs['Fac'], rust_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], paint_fade.inputs['Vector'])
    links.new(paint_fade.outputs['Fac'], paint_ramp.inputs['Fac'])
    links.new(chip.outputs['Result'], surface.inputs['Factor'])
    links.new(paint_ramp.outputs['Color'], surface.inputs['A'])
    links.new(rust_ramp.outputs['Color'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(chip.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(chip.outputs['Result'], relief.inputs['Value'])
    links.new(rust.outputs['Fac'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    flakes.inputs['Scale'].default_value = 4.0
    flakes.inputs['Detail'].default_value = 10.0
    flakes.inputs['Roughness'].default_value = 0.65
    flake_edge.inputs['Scale'].default_value = 18.0
    loss.inputs['Value_001'].default_value = -0.5
    chip.inputs['From Min'].default_value = 0.47
    chip.inputs['From Max'].default_value = 0.5
    rust.inputs['Scale'].default_value = 40.0
    rust.inputs['Detail'].default_value = 6.0
    rust_ramp.color_ramp.elements[0].position = 0.35
    rust_ramp.color_ramp.elements[0].color = [0.05, 0.018, 0.008, 1.0]
    rust_ramp.color_ramp.elements[1].position = 0.7
    rust_ramp.color_ramp.elements[1].color = [0.2, 0.065, 0.02, 1.0]
    paint_fade.inputs['Scale'].default_value = 2.0
    paint_fade.inputs['Detail'].default_value = 6.0
    paint_ramp.color_ramp.elements[0].position = 0.3
    paint_ramp.color_ramp.elements[0].color = [0.2, 0.012, 0.01, 1.0]
    paint_ramp.color_ramp.elements[1].position = 0.75
    paint_ramp.color_ramp.elements[1].color = [0.3, 0.022, 0.016, 1.0]
    rough.inputs['To Min'].default_value = 0.45
    rough.inputs['To Max'].default_value = 0.9
    relief.inputs['Value_001'].default_value = -0.6
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.003

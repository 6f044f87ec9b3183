# matfarm: dialect=named blender=5.0
# family: metal
# name: Chipped Green Paint on Metal
# tags: metal, painted, chipped, green, worn, industrial, machinery, rust
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    chips = nodes.new('ShaderNodeTexNoise')
    chip_mask = nodes.new('ShaderNodeMapRange')
    rim = nodes.new('ShaderNodeMapRange')
    paint = nodes.new('ShaderNodeTexNoise')
    paint_ramp = nodes.new('ShaderNodeValToRGB')
    rust = nodes.new('ShaderNodeTexNoise')
    rust_ramp = nodes.new('ShaderNodeValToRGB')
    under = nodes.new('ShaderNodeMix')
    surface = nodes.new('ShaderNodeMix')
    metallic = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    under.data_type = 'RGBA'
    surface.data_type = 'RGBA'
    metallic.operation = 'SUBTRACT'
    height.operation = 'ADD'

    links.new(coords.outputs['Object'], chips.inputs['Vector'])
    links.new(coords.outputs['Object'], paint.inputs['Vector'])
    links.new(coords.outputs['Object'], rust.inputs['Vector'])
    links.new(chips.outputs['Fac'], chip_mask.inputs['Value'])
    links.new(chips.outputs['Fac'], rim.inputs['Value'])
    links.new(paint.outputs['Fac'], paint_ramp.inputs['Fac'])
    links.new(rust.outputs['Fac'], rust_ramp.inputs['Fac'])
    links.new(rust.outputs['Fac'], under.inputs['Factor'])
    links.new(rust_ramp.outputs['Color'], under.inputs['B'])
    links.new(chip_mask.outputs['Result'], surface.inputs['Factor'])
    links.new(under.outputs['Result'], surface.inputs['A'])
    links.new(paint_ramp.outputs['Color'], surface.inputs['B'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(chip_mask.outputs['Result'], metallic.inputs['Value_001'])
    links.new(metallic.outputs['Value'], bsdf.inputs['Metallic'])
    links.new(chip_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(chip_mask.outputs['Result'], height.inputs['Value'])
    links.new(rim.outputs['Result'], height.inputs['Value_001'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    chips.inputs['Scale'].default_value = 5.0
    chips.inputs['Detail'].default_value = 12.0
    chips.inputs['Roughness'].default_value = 0.72
    chip_mask.inputs['From Min'].default_value = 0.44
    chip_mask.inputs['From Max'].default_value = 0.46
    rim.inputs['From Min'].default_value = 0.46
    rim.inputs['From Max'].default_value = 0.5
    rim.inputs['To Min'].default_value = 0.3
    rim.inputs['To Max'].default_value = 0.0
    paint.inputs['Scale'].default_value = 3.0
    paint.inputs['Detail'].default_value = 6.0
    paint_ramp.color_ramp.elements[0].position = 0.3
    paint_ramp.color_ramp.elements[0].color = [0.015, 0.06, 0.03, 1.0]
    paint_ramp.color_ramp.elements[1].position = 0.7
    paint_ramp.color_ramp.elements[1].color = [0.03, 0.1, 0.05, 1.0]
    rust.inputs['Scale'].default_value = 20.0
    rust.inputs['Detail'].default_value = 6.0
    rust_ramp.color_ramp.elements[0].position = 0.4
    rust_ramp.color_ramp.elements[0].color = [0.3, 0.29, 0.28, 1.0]
    rust_ramp.color_ramp.elements[1].position = 0.65
    rust_ramp.color_ramp.elements[1].color = [0.25, 0.09, 0.03, 1.0]
    under.inputs['A'].default_value = [0.35, 0.34, 0.33, 1.0]
    metallic.inputs['Value'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.4
    rough.inputs['To Max'].default_value = 0.55
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.002

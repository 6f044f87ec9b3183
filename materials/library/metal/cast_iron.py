# matfarm: dialect=named blender=5.0
# family: metal
# name: Cast Iron
# tags: metal, iron, cast iron, dark grey, black, sand cast, rough, matte, grainy
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    sand = nodes.new('ShaderNodeTexVoronoi')
    grit = nodes.new('ShaderNodeTexNoise')
    surface = nodes.new('ShaderNodeMath')
    stain = nodes.new('ShaderNodeTexNoise')
    iron_ramp = nodes.new('ShaderNodeValToRGB')
    speck_ramp = nodes.new('ShaderNodeValToRGB')
    speck_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    sand.feature = 'F1'
    surface.operation = 'MULTIPLY_ADD'
    speck_mix.data_type = 'RGBA'
    speck_mix.blend_type = 'LIGHTEN'

    links.new(coords.outputs['Object'], sand.inputs['Vector'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(sand.outputs['Distance'], surface.inputs['Value'])
    links.new(grit.outputs['Fac'], surface.inputs['Value_002'])
    links.new(coords.outputs['Object'], stain.inputs['Vector'])
    links.new(stain.outputs['Fac'], iron_ramp.inputs['Fac'])
    links.new(grit.outputs['Fac'], speck_ramp.inputs['Fac'])
    links.new(iron_ramp.outputs['Color'], speck_mix.inputs['A'])
    links.new(speck_ramp.outputs['Color'], speck_mix.inputs['B'])
    links.new(speck_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(stain.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(surface.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    sand.inputs['Scale'].default_value = 150.0
    grit.inputs['Scale'].default_value = 120.0
    grit.inputs['Detail'].default_value = 4.0
    surface.inputs['Value_001'].default_value = 0.6
    stain.inputs['Scale'].default_value = 2.0
    stain.inputs['Detail'].default_value = 8.0
    iron_ramp.color_ramp.elements[0].position = 0.3
    iron_ramp.color_ramp.elements[0].color = [0.035, 0.035, 0.036, 1.0]
    iron_ramp.color_ramp.elements[1].position = 0.75
    iron_ramp.color_ramp.elements[1].color = [0.07, 0.065, 0.062, 1.0]
    speck_ramp.color_ramp.elements[0].position = 0.6
    speck_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    speck_ramp.color_ramp.elements[1].position = 0.75
    speck_ramp.color_ramp.elements[1].color = [0.14, 0.14, 0.14, 1.0]
    speck_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.55
    rough.inputs['To Max'].default_value = 0.75
    bsdf.inputs['Metallic'].default_value = 0.7
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.004

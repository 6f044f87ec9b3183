# matfarm: dialect=named blender=5.0
# family: metal
# name: Dark Metallic Flake Paint
# tags: metal, paint, car paint, metallic flake, sparkle, dark grey, gunmetal, clear coat, glossy
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    flakes = nodes.new('ShaderNodeTexVoronoi')
    flake_ramp = nodes.new('ShaderNodeValToRGB')
    mottle = nodes.new('ShaderNodeTexNoise')
    base_ramp = nodes.new('ShaderNodeValToRGB')
    sparkle = nodes.new('ShaderNodeMix')
    flake_rough = nodes.new('ShaderNodeMapRange')
    flake_tilt = nodes.new('ShaderNodeBump')

    flakes.feature = 'F1'
    sparkle.data_type = 'RGBA'
    sparkle.blend_type = 'SCREEN'

    links.new(coords.outputs['Object'], flakes.inputs['Vector'])
    links.new(flakes.outputs['Color'], flake_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], mottle.inputs['Vector'])
    links.new(mottle.outputs['Fac'], base_ramp.inputs['Fac'])
    links.new(base_ramp.outputs['Color'], sparkle.inputs['A'])
    links.new(flake_ramp.outputs['Color'], sparkle.inputs['B'])
    links.new(sparkle.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(flakes.outputs['Color'], flake_rough.inputs['Value'])
    links.new(flake_rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(flakes.outputs['Color'], flake_tilt.inputs['Height'])
    links.new(flake_tilt.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    flakes.inputs['Scale'].default_value = 350.0
    flakes.inputs['Randomness'].default_value = 1.0
    flake_ramp.color_ramp.elements[0].position = 0.75
    flake_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    flake_ramp.color_ramp.elements[1].position = 1.0
    flake_ramp.color_ramp.elements[1].color = [0.45, 0.46, 0.48, 1.0]
    mottle.inputs['Scale'].default_value = 1.5
    mottle.inputs['Detail'].default_value = 3.0
    base_ramp.color_ramp.elements[0].position = 0.3
    base_ramp.color_ramp.elements[0].color = [0.045, 0.048, 0.052, 1.0]
    base_ramp.color_ramp.elements[1].position = 0.7
    base_ramp.color_ramp.elements[1].color = [0.065, 0.068, 0.072, 1.0]
    sparkle.inputs['Factor'].default_value = 1.0
    flake_rough.inputs['To Min'].default_value = 0.45
    flake_rough.inputs['To Max'].default_value = 0.25
    bsdf.inputs['Metallic'].default_value = 0.85
    bsdf.inputs['Coat Weight'].default_value = 1.0
    bsdf.inputs['Coat Roughness'].default_value = 0.03
    bsdf.inputs['Coat IOR'].default_value = 1.5
    flake_tilt.inputs['Strength'].default_value = 0.3
    flake_tilt.inputs['Distance'].default_value = 0.0005

# matfarm: dialect=named blender=5.0
# family: metal
# name: Midnight Blue Metallic Paint
# tags: metal, paint, car paint, metallic flake, sparkle, dark blue, navy, clear coat, glossy
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    glints = nodes.new('ShaderNodeTexWhiteNoise')
    glint_ramp = nodes.new('ShaderNodeValToRGB')
    flakes = nodes.new('ShaderNodeTexVoronoi')
    flake_ramp = nodes.new('ShaderNodeValToRGB')
    combine = nodes.new('ShaderNodeMix')
    flop = nodes.new('ShaderNodeLayerWeight')
    flop_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')

    flakes.feature = 'F1'
    combine.data_type = 'RGBA'
    combine.blend_type = 'ADD'
    flop_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], glints.inputs['Vector'])
    links.new(glints.outputs['Value'], glint_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], flakes.inputs['Vector'])
    links.new(flakes.outputs['Color'], flake_ramp.inputs['Fac'])
    links.new(flake_ramp.outputs['Color'], combine.inputs['A'])
    links.new(glint_ramp.outputs['Color'], combine.inputs['B'])
    links.new(flop.outputs['Facing'], flop_mix.inputs['Factor'])
    links.new(combine.outputs['Result'], flop_mix.inputs['A'])
    links.new(flop_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(flakes.outputs['Distance'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    glint_ramp.color_ramp.elements[0].position = 0.93
    glint_ramp.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    glint_ramp.color_ramp.elements[1].position = 1.0
    glint_ramp.color_ramp.elements[1].color = [0.35, 0.4, 0.55, 1.0]
    flakes.inputs['Scale'].default_value = 260.0
    flake_ramp.color_ramp.elements[0].position = 0.0
    flake_ramp.color_ramp.elements[0].color = [0.008, 0.02, 0.075, 1.0]
    flake_ramp.color_ramp.elements[1].position = 1.0
    flake_ramp.color_ramp.elements[1].color = [0.03, 0.07, 0.2, 1.0]
    combine.inputs['Factor'].default_value = 1.0
    flop.inputs['Blend'].default_value = 0.4
    flop_mix.inputs['B'].default_value = [0.004, 0.008, 0.03, 1.0]
    rough.inputs['To Min'].default_value = 0.25
    rough.inputs['To Max'].default_value = 0.4
    bsdf.inputs['Metallic'].default_value = 0.9
    bsdf.inputs['Coat Weight'].default_value = 1.0
    bsdf.inputs['Coat Roughness'].default_value = 0.02

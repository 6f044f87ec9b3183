# matfarm: dialect=named blender=5.0
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stretch = nodes.new('ShaderNodeMapping')
    streaks = nodes.new('ShaderNodeTexNoise')
    tone = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    links.new(coords.outputs['Object'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], streaks.inputs['Vector'])
    links.new(streaks.outputs['Fac'], tone.inputs['Fac'])
    links.new(tone.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(streaks.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stretch.inputs['Scale'].default_value = [40.0, 1.0, 1.0]
    streaks.inputs['Scale'].default_value = 2.0
    streaks.inputs['Detail'].default_value = 12.0
    streaks.inputs['Roughness'].default_value = 0.7
    tone.color_ramp.elements[0].color = [0.35, 0.36, 0.38, 1.0]
    tone.color_ramp.elements[1].color = [0.85, 0.86, 0.88, 1.0]
    bsdf.inputs['Metallic'].default_value = 1.0
    bsdf.inputs['Roughness'].default_value = 0.32
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.02

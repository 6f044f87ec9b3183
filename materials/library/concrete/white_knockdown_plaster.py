# matfarm: dialect=named blender=5.0
# family: concrete
# name: White Knockdown Plaster
# tags: plaster, textured, bumpy, knockdown, white, wall, ceiling, matte
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    splats = nodes.new('ShaderNodeTexNoise')
    plateau = nodes.new('ShaderNodeMapRange')
    grit = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], splats.inputs['Vector'])
    links.new(splats.outputs['Fac'], plateau.inputs['Value'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(grit.outputs['Fac'], height.inputs['Value'])
    links.new(plateau.outputs['Result'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], tone_ramp.inputs['Fac'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(tone_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    splats.inputs['Scale'].default_value = 14.0
    splats.inputs['Detail'].default_value = 6.0
    splats.inputs['Roughness'].default_value = 0.55
    splats.inputs['Distortion'].default_value = 0.3
    plateau.inputs['From Min'].default_value = 0.5
    plateau.inputs['From Max'].default_value = 0.56
    plateau.inputs['To Min'].default_value = 0.0
    plateau.inputs['To Max'].default_value = 1.0
    grit.inputs['Scale'].default_value = 220.0
    grit.inputs['Detail'].default_value = 2.0
    grit.inputs['Roughness'].default_value = 0.5
    height.inputs['Value_001'].default_value = 0.15
    tone_ramp.color_ramp.elements[0].position = 0.0
    tone_ramp.color_ramp.elements[0].color = [0.571, 0.546, 0.497, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.9
    tone_ramp.color_ramp.elements[1].color = [0.745, 0.723, 0.672, 1.0]
    bump.inputs['Strength'].default_value = 0.7
    bump.inputs['Distance'].default_value = 0.004
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.3

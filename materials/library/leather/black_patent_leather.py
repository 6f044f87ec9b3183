# matfarm: dialect=named blender=5.0
# family: leather
# name: Black Patent Leather
# tags: leather, patent, black, glossy, mirror, lacquered, creased, shoes
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    creases = nodes.new('ShaderNodeTexWave')
    crease = nodes.new('ShaderNodeMapRange')
    ripple = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    creases.wave_type = 'BANDS'
    creases.wave_profile = 'SIN'
    creases.bands_direction = 'Y'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], creases.inputs['Vector'])
    links.new(creases.outputs['Fac'], crease.inputs['Value'])
    links.new(coords.outputs['Object'], ripple.inputs['Vector'])
    links.new(crease.outputs['Result'], height.inputs['Value'])
    links.new(ripple.outputs['Fac'], height.inputs['Value_002'])
    links.new(crease.outputs['Result'], tone_ramp.inputs['Fac'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(tone_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    creases.inputs['Scale'].default_value = 3.0
    creases.inputs['Distortion'].default_value = 8.0
    creases.inputs['Detail'].default_value = 6.0
    creases.inputs['Detail Scale'].default_value = 2.0
    creases.inputs['Detail Roughness'].default_value = 0.5
    crease.inputs['From Min'].default_value = 0.0
    crease.inputs['From Max'].default_value = 0.25
    crease.inputs['To Min'].default_value = 0.0
    crease.inputs['To Max'].default_value = 1.0
    ripple.inputs['Scale'].default_value = 3.0
    ripple.inputs['Detail'].default_value = 2.0
    ripple.inputs['Roughness'].default_value = 0.5
    height.inputs['Value_001'].default_value = 0.3
    tone_ramp.color_ramp.elements[0].position = 0.0
    tone_ramp.color_ramp.elements[0].color = [0.001, 0.001, 0.001, 1.0]
    tone_ramp.color_ramp.elements[1].position = 1.0
    tone_ramp.color_ramp.elements[1].color = [0.008, 0.008, 0.008, 1.0]
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.01
    bsdf.inputs['Roughness'].default_value = 0.05
    bsdf.inputs['Specular IOR Level'].default_value = 0.6
    bsdf.inputs['Coat Weight'].default_value = 1.0
    bsdf.inputs['Coat Roughness'].default_value = 0.02

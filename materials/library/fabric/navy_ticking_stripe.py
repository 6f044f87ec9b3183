# matfarm: dialect=named blender=5.0
# family: fabric
# name: Navy Ticking Stripe
# tags: fabric, stripes, ticking, navy, cream, cotton, twill, mattress
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stripes = nodes.new('ShaderNodeTexWave')
    stripe_ramp = nodes.new('ShaderNodeValToRGB')
    twill = nodes.new('ShaderNodeTexWave')
    twill_fac = nodes.new('ShaderNodeMapRange')
    twill_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    stripes.wave_type = 'BANDS'
    stripes.wave_profile = 'SAW'
    stripes.bands_direction = 'X'
    stripe_ramp.color_ramp.interpolation = 'CONSTANT'
    twill.wave_type = 'BANDS'
    twill.wave_profile = 'SIN'
    twill.bands_direction = 'DIAGONAL'
    twill_mix.data_type = 'RGBA'
    twill_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], stripes.inputs['Vector'])
    links.new(stripes.outputs['Fac'], stripe_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], twill.inputs['Vector'])
    links.new(twill.outputs['Fac'], twill_fac.inputs['Value'])
    links.new(twill_fac.outputs['Result'], twill_mix.inputs['Factor'])
    links.new(stripe_ramp.outputs['Color'], twill_mix.inputs['A'])
    links.new(twill.outputs['Fac'], bump.inputs['Height'])
    links.new(twill_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stripes.inputs['Scale'].default_value = 3.5
    stripes.inputs['Distortion'].default_value = 0.0
    stripes.inputs['Detail'].default_value = 0.0
    stripes.inputs['Detail Scale'].default_value = 1.0
    stripes.inputs['Detail Roughness'].default_value = 0.5
    stripe_ramp.color_ramp.elements[0].position = 0.0
    stripe_ramp.color_ramp.elements[0].color = [0.807, 0.745, 0.597, 1.0]
    stripe_ramp.color_ramp.elements[1].position = 0.1
    stripe_ramp.color_ramp.elements[1].color = [0.02, 0.031, 0.102, 1.0]
    stop = stripe_ramp.color_ramp.elements.new(0.16)
    stop.color = [0.807, 0.745, 0.597, 1.0]
    stop = stripe_ramp.color_ramp.elements.new(0.28)
    stop.color = [0.02, 0.031, 0.102, 1.0]
    stop = stripe_ramp.color_ramp.elements.new(0.48)
    stop.color = [0.807, 0.745, 0.597, 1.0]
    stop = stripe_ramp.color_ramp.elements.new(0.6)
    stop.color = [0.02, 0.031, 0.102, 1.0]
    stop = stripe_ramp.color_ramp.elements.new(0.66)
    stop.color = [0.807, 0.745, 0.597, 1.0]
    twill.inputs['Scale'].default_value = 55.0
    twill.inputs['Distortion'].default_value = 0.0
    twill.inputs['Detail'].default_value = 0.0
    twill.inputs['Detail Scale'].default_value = 1.0
    twill.inputs['Detail Roughness'].default_value = 0.5
    twill_fac.inputs['From Min'].default_value = 0.0
    twill_fac.inputs['From Max'].default_value = 1.0
    twill_fac.inputs['To Min'].default_value = 0.0
    twill_fac.inputs['To Max'].default_value = 0.15
    twill_mix.inputs['B'].default_value = [0.479, 0.434, 0.352, 1.0]
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.3

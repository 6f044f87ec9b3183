# matfarm: dialect=named blender=5.0
# family: leather
# name: Black Nappa Leather
# tags: leather, black, nappa, smooth, soft, wrinkled, car seat, glossy
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grain = nodes.new('ShaderNodeTexVoronoi')
    wrinkles = nodes.new('ShaderNodeTexNoise')
    wrinkle_ramp = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    grain.feature = 'F1'
    wrinkles.noise_type = 'RIDGED_MULTIFRACTAL'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(coords.outputs['Object'], wrinkles.inputs['Vector'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(wrinkles.outputs['Fac'], wrinkle_ramp.inputs['Value'])
    links.new(grain.outputs['Distance'], height.inputs['Value'])
    links.new(wrinkle_ramp.outputs['Result'], height.inputs['Value_002'])
    links.new(tone.outputs['Fac'], tone_ramp.inputs['Fac'])
    links.new(tone_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(wrinkle_ramp.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grain.inputs['Scale'].default_value = 160.0
    wrinkles.inputs['Scale'].default_value = 7.0
    wrinkles.inputs['Detail'].default_value = 6.0
    wrinkles.inputs['Roughness'].default_value = 0.55
    wrinkles.inputs['Lacunarity'].default_value = 2.2
    wrinkle_ramp.inputs['From Min'].default_value = 0.4
    wrinkle_ramp.inputs['From Max'].default_value = 1.1
    height.inputs['Value_001'].default_value = 0.12
    tone.inputs['Scale'].default_value = 10.0
    tone.inputs['Detail'].default_value = 5.0
    tone_ramp.color_ramp.elements[0].color = [0.015, 0.014, 0.014, 1.0]
    tone_ramp.color_ramp.elements[1].color = [0.06, 0.055, 0.05, 1.0]
    rough.inputs['To Min'].default_value = 0.38
    rough.inputs['To Max'].default_value = 0.6
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.2
    bsdf.inputs['Coat Roughness'].default_value = 0.25
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.008

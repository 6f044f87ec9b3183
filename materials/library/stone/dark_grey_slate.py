# matfarm: dialect=named blender=5.0
# family: stone
# name: Dark Grey Riven Slate
# tags: stone, slate, dark grey, charcoal, riven, layered, matte, natural, roof, floor
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    mapping = nodes.new('ShaderNodeMapping')
    layers = nodes.new('ShaderNodeTexWave')
    steps = nodes.new('ShaderNodeMath')
    ripple = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    slate_ramp = nodes.new('ShaderNodeValToRGB')
    sheen = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    layers.wave_type = 'BANDS'
    layers.bands_direction = 'X'
    layers.wave_profile = 'SAW'
    steps.operation = 'SNAP'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], mapping.inputs['Vector'])
    links.new(mapping.outputs['Vector'], layers.inputs['Vector'])
    links.new(layers.outputs['Fac'], steps.inputs['Value'])
    links.new(mapping.outputs['Vector'], ripple.inputs['Vector'])
    links.new(ripple.outputs['Fac'], height.inputs['Value'])
    links.new(steps.outputs['Value'], height.inputs['Value_002'])
    links.new(mapping.outputs['Vector'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], slate_ramp.inputs['Fac'])
    links.new(slate_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(tone.outputs['Fac'], sheen.inputs['Value'])
    links.new(sheen.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    mapping.inputs['Rotation'].default_value = [0.0, 0.0, 0.2]
    layers.inputs['Scale'].default_value = 5.0
    layers.inputs['Distortion'].default_value = 4.0
    layers.inputs['Detail'].default_value = 4.0
    steps.inputs['Value_001'].default_value = 0.25
    ripple.inputs['Scale'].default_value = 25.0
    ripple.inputs['Detail'].default_value = 8.0
    ripple.inputs['Roughness'].default_value = 0.6
    height.inputs['Value_001'].default_value = 0.4
    tone.inputs['Scale'].default_value = 12.0
    tone.inputs['Detail'].default_value = 10.0
    tone.inputs['Roughness'].default_value = 0.6
    slate_ramp.color_ramp.elements[0].position = 0.3
    slate_ramp.color_ramp.elements[0].color = [0.012, 0.013, 0.015, 1.0]
    slate_ramp.color_ramp.elements[1].position = 0.75
    slate_ramp.color_ramp.elements[1].color = [0.055, 0.057, 0.062, 1.0]
    sheen.inputs['To Min'].default_value = 0.55
    sheen.inputs['To Max'].default_value = 0.8
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.01

# matfarm: dialect=named blender=5.0
# family: organic
# name: Pine Bark
# tags: organic, bark, pine, tree, furrowed, plates, brown, rough
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stretch = nodes.new('ShaderNodeMapping')
    warp = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    plates = nodes.new('ShaderNodeTexVoronoi')
    ridge = nodes.new('ShaderNodeMapRange')
    flakes = nodes.new('ShaderNodeTexNoise')
    height = nodes.new('ShaderNodeMath')
    bark_ramp = nodes.new('ShaderNodeValToRGB')
    tone = nodes.new('ShaderNodeTexNoise')
    tone_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'VECTOR'
    plates.feature = 'DISTANCE_TO_EDGE'
    height.operation = 'MULTIPLY_ADD'
    tone_mix.data_type = 'RGBA'
    tone_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], stretch.inputs['Vector'])
    links.new(stretch.outputs['Vector'], warp.inputs['Vector'])
    links.new(stretch.outputs['Vector'], warp_mix.inputs['A'])
    links.new(warp.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], plates.inputs['Vector'])
    links.new(plates.outputs['Distance'], ridge.inputs['Value'])
    links.new(stretch.outputs['Vector'], flakes.inputs['Vector'])
    links.new(flakes.outputs['Fac'], height.inputs['Value'])
    links.new(ridge.outputs['Result'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bark_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(bark_ramp.outputs['Color'], tone_mix.inputs['A'])
    links.new(tone.outputs['Color'], tone_mix.inputs['B'])
    links.new(tone_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stretch.inputs['Scale'].default_value = [1.0, 0.3, 1.0]
    warp.inputs['Scale'].default_value = 4.0
    warp.inputs['Detail'].default_value = 4.0
    warp_mix.inputs['Factor'].default_value = 0.25
    plates.inputs['Scale'].default_value = 9.0
    plates.inputs['Randomness'].default_value = 1.0
    ridge.inputs['From Min'].default_value = 0.0
    ridge.inputs['From Max'].default_value = 0.5
    flakes.inputs['Scale'].default_value = 30.0
    flakes.inputs['Detail'].default_value = 10.0
    flakes.inputs['Roughness'].default_value = 0.7
    height.inputs['Value_001'].default_value = 0.35
    bark_ramp.color_ramp.elements[0].position = 0.15
    bark_ramp.color_ramp.elements[0].color = [0.01, 0.006, 0.004, 1.0]
    bark_ramp.color_ramp.elements[1].position = 1.0
    bark_ramp.color_ramp.elements[1].color = [0.2, 0.1, 0.055, 1.0]
    stop = bark_ramp.color_ramp.elements.new(0.6)
    stop.color = [0.08, 0.04, 0.022, 1.0]
    tone.inputs['Scale'].default_value = 6.0
    tone.inputs['Detail'].default_value = 4.0
    tone_mix.inputs['Factor'].default_value = 0.3
    bsdf.inputs['Roughness'].default_value = 0.92
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.03

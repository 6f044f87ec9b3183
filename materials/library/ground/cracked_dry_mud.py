# matfarm: dialect=named blender=5.0
# family: ground
# name: Cracked Dry Mud
# tags: ground, mud, cracked, clay, desert, dry lake, drought, polygons
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    plates = nodes.new('ShaderNodeTexVoronoi')
    cracks = nodes.new('ShaderNodeMapRange')
    curl = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    tone = nodes.new('ShaderNodeTexNoise')
    mud_ramp = nodes.new('ShaderNodeValToRGB')
    crack_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'VECTOR'
    plates.feature = 'DISTANCE_TO_EDGE'
    height.operation = 'MULTIPLY'
    crack_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], warp.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(warp.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], plates.inputs['Vector'])
    links.new(plates.outputs['Distance'], cracks.inputs['Value'])
    links.new(plates.outputs['Distance'], curl.inputs['Value'])
    links.new(cracks.outputs['Result'], height.inputs['Value'])
    links.new(curl.outputs['Result'], height.inputs['Value_001'])
    links.new(coords.outputs['Object'], tone.inputs['Vector'])
    links.new(tone.outputs['Fac'], mud_ramp.inputs['Fac'])
    links.new(cracks.outputs['Result'], crack_mix.inputs['Factor'])
    links.new(mud_ramp.outputs['Color'], crack_mix.inputs['B'])
    links.new(crack_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp.inputs['Scale'].default_value = 6.0
    warp.inputs['Detail'].default_value = 4.0
    warp_mix.inputs['Factor'].default_value = 0.05
    plates.inputs['Scale'].default_value = 7.0
    plates.inputs['Randomness'].default_value = 1.0
    cracks.inputs['From Min'].default_value = 0.01
    cracks.inputs['From Max'].default_value = 0.035
    curl.inputs['From Min'].default_value = 0.05
    curl.inputs['From Max'].default_value = 0.3
    curl.inputs['To Min'].default_value = 1.0
    curl.inputs['To Max'].default_value = 0.7
    tone.inputs['Scale'].default_value = 12.0
    tone.inputs['Detail'].default_value = 8.0
    mud_ramp.color_ramp.elements[0].position = 0.3
    mud_ramp.color_ramp.elements[0].color = [0.25, 0.17, 0.1, 1.0]
    mud_ramp.color_ramp.elements[1].position = 0.7
    mud_ramp.color_ramp.elements[1].color = [0.4, 0.3, 0.19, 1.0]
    crack_mix.inputs['A'].default_value = [0.03, 0.02, 0.012, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.93
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.015

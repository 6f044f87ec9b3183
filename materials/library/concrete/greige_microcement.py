# matfarm: dialect=named blender=5.0
# family: concrete
# name: Greige Microcement
# tags: concrete, microcement, greige, trowelled, seamless, satin, smooth, bathroom
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    sweep_map_a = nodes.new('ShaderNodeMapping')
    sweep_a = nodes.new('ShaderNodeTexNoise')
    sweep_map_b = nodes.new('ShaderNodeMapping')
    sweep_b = nodes.new('ShaderNodeTexNoise')
    cloud = nodes.new('ShaderNodeMath')
    grit = nodes.new('ShaderNodeTexNoise')
    tone_ramp = nodes.new('ShaderNodeValToRGB')
    rough = nodes.new('ShaderNodeMapRange')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    cloud.operation = 'MULTIPLY'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], sweep_map_a.inputs['Vector'])
    links.new(sweep_map_a.outputs['Vector'], sweep_a.inputs['Vector'])
    links.new(coords.outputs['Object'], sweep_map_b.inputs['Vector'])
    links.new(sweep_map_b.outputs['Vector'], sweep_b.inputs['Vector'])
    links.new(sweep_a.outputs['Fac'], cloud.inputs['Value'])
    links.new(sweep_b.outputs['Fac'], cloud.inputs['Value_001'])
    links.new(coords.outputs['Object'], grit.inputs['Vector'])
    links.new(cloud.outputs['Value'], tone_ramp.inputs['Fac'])
    links.new(cloud.outputs['Value'], rough.inputs['Value'])
    links.new(grit.outputs['Fac'], relief.inputs['Value'])
    links.new(cloud.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(tone_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    sweep_map_a.inputs['Rotation'].default_value = [0.0, 0.0, 0.6]
    sweep_map_a.inputs['Scale'].default_value = [1.0, 3.0, 1.0]
    sweep_a.inputs['Scale'].default_value = 3.0
    sweep_a.inputs['Detail'].default_value = 5.0
    sweep_a.inputs['Roughness'].default_value = 0.5
    sweep_map_b.inputs['Rotation'].default_value = [0.0, 0.0, -0.3]
    sweep_map_b.inputs['Scale'].default_value = [3.0, 1.0, 1.0]
    sweep_b.inputs['Scale'].default_value = 2.0
    sweep_b.inputs['Detail'].default_value = 5.0
    sweep_b.inputs['Roughness'].default_value = 0.5
    grit.inputs['Scale'].default_value = 240.0
    grit.inputs['Detail'].default_value = 3.0
    grit.inputs['Roughness'].default_value = 0.5
    tone_ramp.color_ramp.elements[0].position = 0.1
    tone_ramp.color_ramp.elements[0].color = [0.195, 0.168, 0.133, 1.0]
    tone_ramp.color_ramp.elements[1].position = 0.28
    tone_ramp.color_ramp.elements[1].color = [0.332, 0.296, 0.246, 1.0]
    stop = tone_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.468, 0.423, 0.361, 1.0]
    rough.inputs['From Min'].default_value = 0.1
    rough.inputs['From Max'].default_value = 0.5
    rough.inputs['To Min'].default_value = 0.45
    rough.inputs['To Max'].default_value = 0.3
    relief.inputs['Value_001'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Specular IOR Level'].default_value = 0.45

# matfarm: dialect=named blender=5.0
# family: ground
# name: Green Lawn Grass
# tags: ground, grass, lawn, green, blades, turf, garden, meadow, fresh
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    dir_a = nodes.new('ShaderNodeMapping')
    dir_b = nodes.new('ShaderNodeMapping')
    dir_c = nodes.new('ShaderNodeMapping')
    blades_a = nodes.new('ShaderNodeTexNoise')
    blades_b = nodes.new('ShaderNodeTexNoise')
    blades_c = nodes.new('ShaderNodeTexNoise')
    top_ab = nodes.new('ShaderNodeMath')
    top = nodes.new('ShaderNodeMath')
    depth = nodes.new('ShaderNodeMapRange')
    grass_ramp = nodes.new('ShaderNodeValToRGB')
    patches = nodes.new('ShaderNodeTexNoise')
    patch_ramp = nodes.new('ShaderNodeValToRGB')
    patch_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    dir_a.vector_type = 'TEXTURE'
    dir_b.vector_type = 'TEXTURE'
    dir_c.vector_type = 'TEXTURE'
    top_ab.operation = 'MAXIMUM'
    top.operation = 'MAXIMUM'
    patch_mix.data_type = 'RGBA'
    patch_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], dir_a.inputs['Vector'])
    links.new(coords.outputs['Object'], dir_b.inputs['Vector'])
    links.new(coords.outputs['Object'], dir_c.inputs['Vector'])
    links.new(dir_a.outputs['Vector'], blades_a.inputs['Vector'])
    links.new(dir_b.outputs['Vector'], blades_b.inputs['Vector'])
    links.new(dir_c.outputs['Vector'], blades_c.inputs['Vector'])
    links.new(blades_a.outputs['Fac'], top_ab.inputs['Value'])
    links.new(blades_b.outputs['Fac'], top_ab.inputs['Value_001'])
    links.new(top_ab.outputs['Value'], top.inputs['Value'])
    links.new(blades_c.outputs['Fac'], top.inputs['Value_001'])
    links.new(top.outputs['Value'], depth.inputs['Value'])
    links.new(depth.outputs['Result'], grass_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], patches.inputs['Vector'])
    links.new(patches.outputs['Fac'], patch_ramp.inputs['Fac'])
    links.new(grass_ramp.outputs['Color'], patch_mix.inputs['A'])
    links.new(patch_ramp.outputs['Color'], patch_mix.inputs['B'])
    links.new(patch_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(depth.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(depth.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    dir_a.inputs['Rotation'].default_value = [0.0, 0.0, 0.3]
    dir_a.inputs['Scale'].default_value = [0.04, 0.006, 1.0]
    dir_b.inputs['Rotation'].default_value = [0.0, 0.0, 1.5]
    dir_b.inputs['Scale'].default_value = [0.035, 0.006, 1.0]
    dir_c.inputs['Rotation'].default_value = [0.0, 0.0, 2.5]
    dir_c.inputs['Scale'].default_value = [0.045, 0.007, 1.0]
    blades_a.inputs['Scale'].default_value = 1.0
    blades_a.inputs['Detail'].default_value = 2.0
    blades_b.inputs['Scale'].default_value = 1.0
    blades_b.inputs['Detail'].default_value = 2.0
    blades_c.inputs['Scale'].default_value = 1.0
    blades_c.inputs['Detail'].default_value = 2.0
    depth.inputs['From Min'].default_value = 0.45
    depth.inputs['From Max'].default_value = 0.75
    grass_ramp.color_ramp.elements[0].position = 0.0
    grass_ramp.color_ramp.elements[0].color = [0.004, 0.012, 0.002, 1.0]
    grass_ramp.color_ramp.elements[1].position = 1.0
    grass_ramp.color_ramp.elements[1].color = [0.16, 0.32, 0.04, 1.0]
    stop = grass_ramp.color_ramp.elements.new(0.45)
    stop.color = [0.04, 0.12, 0.015, 1.0]
    patches.inputs['Scale'].default_value = 2.0
    patches.inputs['Detail'].default_value = 5.0
    patch_ramp.color_ramp.elements[0].position = 0.3
    patch_ramp.color_ramp.elements[0].color = [0.75, 0.8, 0.6, 1.0]
    patch_ramp.color_ramp.elements[1].position = 0.7
    patch_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    patch_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.9
    rough.inputs['To Max'].default_value = 0.6
    bsdf.inputs['Specular IOR Level'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.8
    bump.inputs['Distance'].default_value = 0.01

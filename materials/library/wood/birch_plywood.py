# matfarm: dialect=named blender=5.0
# family: wood
# name: Birch Plywood
# tags: wood, plywood, birch, rotary cut, pale, veneer, sheet, raw, matte
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    peel_stretch = nodes.new('ShaderNodeMapping')
    figure = nodes.new('ShaderNodeTexNoise')
    cloud = nodes.new('ShaderNodeTexNoise')
    grain = nodes.new('ShaderNodeMath')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    patch_map = nodes.new('ShaderNodeMapping')
    patches = nodes.new('ShaderNodeTexVoronoi')
    patch = nodes.new('ShaderNodeMapRange')
    patch_mix = nodes.new('ShaderNodeMix')
    pores = nodes.new('ShaderNodeTexNoise')
    pore_mix = nodes.new('ShaderNodeMix')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    grain.operation = 'MULTIPLY_ADD'
    patch_mix.data_type = 'RGBA'
    pore_mix.data_type = 'RGBA'
    pore_mix.blend_type = 'OVERLAY'
    relief.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], peel_stretch.inputs['Vector'])
    links.new(peel_stretch.outputs['Vector'], figure.inputs['Vector'])
    links.new(coords.outputs['Object'], cloud.inputs['Vector'])
    links.new(cloud.outputs['Fac'], grain.inputs['Value'])
    links.new(figure.outputs['Fac'], grain.inputs['Value_002'])
    links.new(grain.outputs['Value'], wood_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], patch_map.inputs['Vector'])
    links.new(patch_map.outputs['Vector'], patches.inputs['Vector'])
    links.new(patches.outputs['Distance'], patch.inputs['Value'])
    links.new(patch.outputs['Result'], patch_mix.inputs['Factor'])
    links.new(wood_ramp.outputs['Color'], patch_mix.inputs['A'])
    links.new(peel_stretch.outputs['Vector'], pores.inputs['Vector'])
    links.new(patch_mix.outputs['Result'], pore_mix.inputs['A'])
    links.new(pores.outputs['Color'], pore_mix.inputs['B'])
    links.new(pores.outputs['Fac'], relief.inputs['Value'])
    links.new(grain.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(pore_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    peel_stretch.inputs['Scale'].default_value = [0.25, 2.5, 1.0]
    figure.inputs['Scale'].default_value = 2.5
    figure.inputs['Detail'].default_value = 8.0
    figure.inputs['Roughness'].default_value = 0.62
    cloud.inputs['Scale'].default_value = 1.5
    cloud.inputs['Detail'].default_value = 4.0
    cloud.inputs['Roughness'].default_value = 0.5
    grain.inputs['Value_001'].default_value = 0.3
    wood_ramp.color_ramp.elements[0].position = 0.5
    wood_ramp.color_ramp.elements[0].color = [0.584, 0.402, 0.202, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.75
    wood_ramp.color_ramp.elements[1].color = [0.745, 0.578, 0.342, 1.0]
    patch_map.inputs['Scale'].default_value = [0.35, 1.0, 1.0]
    patches.inputs['Scale'].default_value = 3.0
    patches.inputs['Randomness'].default_value = 1.0
    patch.inputs['From Min'].default_value = 0.05
    patch.inputs['From Max'].default_value = 0.06
    patch.inputs['To Min'].default_value = 1.0
    patch.inputs['To Max'].default_value = 0.0
    patch_mix.inputs['B'].default_value = [0.694, 0.533, 0.305, 1.0]
    pores.inputs['Scale'].default_value = 160.0
    pores.inputs['Detail'].default_value = 3.0
    pores.inputs['Roughness'].default_value = 0.5
    pore_mix.inputs['Factor'].default_value = 0.12
    relief.inputs['Value_001'].default_value = 0.4
    bump.inputs['Strength'].default_value = 0.25
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.65
    bsdf.inputs['Specular IOR Level'].default_value = 0.4

# matfarm: dialect=named blender=5.0
# family: wood
# name: Walnut Basket-Weave Parquet
# tags: wood, walnut, parquet, basket weave, floor, dark, brown, satin
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    squares = nodes.new('ShaderNodeTexChecker')
    slats_x = nodes.new('ShaderNodeTexWave')
    slats_y = nodes.new('ShaderNodeTexWave')
    slat = nodes.new('ShaderNodeMix')
    seam = nodes.new('ShaderNodeMath')
    grain_x = nodes.new('ShaderNodeMapping')
    grain_along_x = nodes.new('ShaderNodeTexNoise')
    grain_y = nodes.new('ShaderNodeMapping')
    grain_along_y = nodes.new('ShaderNodeTexNoise')
    grain = nodes.new('ShaderNodeMix')
    wood_ramp = nodes.new('ShaderNodeValToRGB')
    seam_mix = nodes.new('ShaderNodeMix')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    slats_x.wave_type = 'BANDS'
    slats_x.wave_profile = 'SAW'
    slats_x.bands_direction = 'X'
    slats_y.wave_type = 'BANDS'
    slats_y.wave_profile = 'SAW'
    slats_y.bands_direction = 'Y'
    slat.data_type = 'FLOAT'
    seam.operation = 'GREATER_THAN'
    grain.data_type = 'FLOAT'
    seam_mix.data_type = 'RGBA'
    relief.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], squares.inputs['Vector'])
    links.new(coords.outputs['Object'], slats_x.inputs['Vector'])
    links.new(coords.outputs['Object'], slats_y.inputs['Vector'])
    links.new(squares.outputs['Fac'], slat.inputs['Factor'])
    links.new(slats_y.outputs['Fac'], slat.inputs['A'])
    links.new(slats_x.outputs['Fac'], slat.inputs['B'])
    links.new(slat.outputs['Result'], seam.inputs['Value'])
    links.new(coords.outputs['Object'], grain_x.inputs['Vector'])
    links.new(grain_x.outputs['Vector'], grain_along_x.inputs['Vector'])
    links.new(coords.outputs['Object'], grain_y.inputs['Vector'])
    links.new(grain_y.outputs['Vector'], grain_along_y.inputs['Vector'])
    links.new(squares.outputs['Fac'], grain.inputs['Factor'])
    links.new(grain_along_x.outputs['Fac'], grain.inputs['A'])
    links.new(grain_along_y.outputs['Fac'], grain.inputs['B'])
    links.new(grain.outputs['Result'], wood_ramp.inputs['Fac'])
    links.new(seam.outputs['Value'], seam_mix.inputs['Factor'])
    links.new(wood_ramp.outputs['Color'], seam_mix.inputs['A'])
    links.new(grain.outputs['Result'], relief.inputs['Value'])
    links.new(seam.outputs['Value'], relief.inputs['Value_001'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(seam_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    squares.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    squares.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    squares.inputs['Scale'].default_value = 3.5
    slats_x.inputs['Scale'].default_value = 3.3
    slats_x.inputs['Distortion'].default_value = 0.0
    slats_x.inputs['Detail'].default_value = 0.0
    slats_x.inputs['Detail Scale'].default_value = 1.0
    slats_x.inputs['Detail Roughness'].default_value = 0.5
    slats_y.inputs['Scale'].default_value = 3.3
    slats_y.inputs['Distortion'].default_value = 0.0
    slats_y.inputs['Detail'].default_value = 0.0
    slats_y.inputs['Detail Scale'].default_value = 1.0
    slats_y.inputs['Detail Roughness'].default_value = 0.5
    seam.inputs['Value_001'].default_value = 0.97
    grain_x.inputs['Scale'].default_value = [4.0, 60.0, 1.0]
    grain_along_x.inputs['Scale'].default_value = 1.0
    grain_along_x.inputs['Detail'].default_value = 5.0
    grain_along_x.inputs['Roughness'].default_value = 0.5
    grain_along_x.inputs['Distortion'].default_value = 0.5
    grain_y.inputs['Scale'].default_value = [60.0, 4.0, 1.0]
    grain_along_y.inputs['Scale'].default_value = 1.0
    grain_along_y.inputs['Detail'].default_value = 5.0
    grain_along_y.inputs['Roughness'].default_value = 0.5
    grain_along_y.inputs['Distortion'].default_value = 0.5
    wood_ramp.color_ramp.elements[0].position = 0.3
    wood_ramp.color_ramp.elements[0].color = [0.028, 0.012, 0.006, 1.0]
    wood_ramp.color_ramp.elements[1].position = 0.7
    wood_ramp.color_ramp.elements[1].color = [0.112, 0.047, 0.019, 1.0]
    seam_mix.inputs['B'].default_value = [0.007, 0.003, 0.002, 1.0]
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.35
    bsdf.inputs['Specular IOR Level'].default_value = 0.5

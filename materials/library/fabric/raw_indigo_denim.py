# matfarm: dialect=named blender=5.0
# family: fabric
# name: Raw Indigo Denim
# tags: fabric, denim, raw, dark, indigo, blue, twill, jeans, selvedge
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    twill = nodes.new('ShaderNodeTexWave')
    slub_stretch = nodes.new('ShaderNodeMapping')
    slubs = nodes.new('ShaderNodeTexNoise')
    warp_ramp = nodes.new('ShaderNodeValToRGB')
    weft_show = nodes.new('ShaderNodeMapRange')
    weft_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    twill.wave_type = 'BANDS'
    twill.wave_profile = 'SIN'
    twill.bands_direction = 'DIAGONAL'
    weft_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], twill.inputs['Vector'])
    links.new(coords.outputs['Object'], slub_stretch.inputs['Vector'])
    links.new(slub_stretch.outputs['Vector'], slubs.inputs['Vector'])
    links.new(slubs.outputs['Fac'], warp_ramp.inputs['Fac'])
    links.new(twill.outputs['Fac'], weft_show.inputs['Value'])
    links.new(weft_show.outputs['Result'], weft_mix.inputs['Factor'])
    links.new(warp_ramp.outputs['Color'], weft_mix.inputs['A'])
    links.new(twill.outputs['Fac'], bump.inputs['Height'])
    links.new(weft_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    twill.inputs['Scale'].default_value = 45.0
    twill.inputs['Distortion'].default_value = 0.0
    twill.inputs['Detail'].default_value = 0.0
    twill.inputs['Detail Scale'].default_value = 1.0
    twill.inputs['Detail Roughness'].default_value = 0.5
    slub_stretch.inputs['Scale'].default_value = [70.0, 2.5, 1.0]
    slubs.inputs['Scale'].default_value = 3.0
    slubs.inputs['Detail'].default_value = 3.0
    slubs.inputs['Roughness'].default_value = 0.5
    warp_ramp.color_ramp.elements[0].position = 0.3
    warp_ramp.color_ramp.elements[0].color = [0.002, 0.003, 0.01, 1.0]
    warp_ramp.color_ramp.elements[1].position = 0.7
    warp_ramp.color_ramp.elements[1].color = [0.005, 0.01, 0.037, 1.0]
    weft_show.inputs['From Min'].default_value = 0.75
    weft_show.inputs['From Max'].default_value = 1.0
    weft_show.inputs['To Min'].default_value = 0.0
    weft_show.inputs['To Max'].default_value = 0.35
    weft_mix.inputs['B'].default_value = [0.102, 0.125, 0.188, 1.0]
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bsdf.inputs['Sheen Weight'].default_value = 0.05

# matfarm: dialect=named blender=5.0
# family: pattern
# name: Candy Stripes
# tags: pattern, stripes, diagonal, candy, multicolour, stylised, wrapping, awning
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    stripes = nodes.new('ShaderNodeTexWave')
    palette = nodes.new('ShaderNodeValToRGB')
    grain = nodes.new('ShaderNodeTexNoise')
    grain_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    stripes.wave_type = 'BANDS'
    stripes.bands_direction = 'DIAGONAL'
    stripes.wave_profile = 'SAW'
    palette.color_ramp.interpolation = 'CONSTANT'
    grain_mix.data_type = 'RGBA'
    grain_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], stripes.inputs['Vector'])
    links.new(stripes.outputs['Fac'], palette.inputs['Fac'])
    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(palette.outputs['Color'], grain_mix.inputs['A'])
    links.new(grain.outputs['Color'], grain_mix.inputs['B'])
    links.new(grain_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(grain.outputs['Fac'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    stripes.inputs['Scale'].default_value = 0.35
    palette.color_ramp.elements[0].position = 0.0
    palette.color_ramp.elements[0].color = [0.8, 0.78, 0.72, 1.0]
    palette.color_ramp.elements[1].position = 0.75
    palette.color_ramp.elements[1].color = [0.02, 0.25, 0.3, 1.0]
    stop = palette.color_ramp.elements.new(0.25)
    stop.color = [0.6, 0.03, 0.06, 1.0]
    stop = palette.color_ramp.elements.new(0.5)
    stop.color = [0.8, 0.78, 0.72, 1.0]
    grain.inputs['Scale'].default_value = 80.0
    grain.inputs['Detail'].default_value = 4.0
    grain_mix.inputs['Factor'].default_value = 0.1
    bsdf.inputs['Roughness'].default_value = 0.45
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.1
    bump.inputs['Distance'].default_value = 0.001

# matfarm: dialect=named blender=5.0
# family: fabric
# name: Emerald Crushed Velvet
# tags: fabric, velvet, crushed, emerald, green, sheen, plush, luxury
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    crush = nodes.new('ShaderNodeTexNoise')
    folds = nodes.new('ShaderNodeMapRange')
    pile_ramp = nodes.new('ShaderNodeValToRGB')
    nap = nodes.new('ShaderNodeTexNoise')
    nap_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    nap_mix.data_type = 'RGBA'
    nap_mix.blend_type = 'OVERLAY'

    links.new(coords.outputs['Object'], crush.inputs['Vector'])
    links.new(crush.outputs['Fac'], folds.inputs['Value'])
    links.new(folds.outputs['Result'], pile_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], nap.inputs['Vector'])
    links.new(pile_ramp.outputs['Color'], nap_mix.inputs['A'])
    links.new(nap.outputs['Color'], nap_mix.inputs['B'])
    links.new(folds.outputs['Result'], bump.inputs['Height'])
    links.new(nap_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    crush.inputs['Scale'].default_value = 2.5
    crush.inputs['Detail'].default_value = 5.0
    crush.inputs['Roughness'].default_value = 0.6
    crush.inputs['Distortion'].default_value = 0.6
    folds.inputs['From Min'].default_value = 0.2
    folds.inputs['From Max'].default_value = 0.8
    folds.inputs['To Min'].default_value = 0.0
    folds.inputs['To Max'].default_value = 1.0
    pile_ramp.color_ramp.elements[0].position = 0.0
    pile_ramp.color_ramp.elements[0].color = [0.001, 0.018, 0.01, 1.0]
    pile_ramp.color_ramp.elements[1].position = 0.6
    pile_ramp.color_ramp.elements[1].color = [0.002, 0.06, 0.023, 1.0]
    stop = pile_ramp.color_ramp.elements.new(1.0)
    stop.color = [0.005, 0.102, 0.037, 1.0]
    nap.inputs['Scale'].default_value = 300.0
    nap.inputs['Detail'].default_value = 4.0
    nap.inputs['Roughness'].default_value = 0.5
    nap_mix.inputs['Factor'].default_value = 0.2
    bump.inputs['Strength'].default_value = 0.15
    bump.inputs['Distance'].default_value = 0.004
    bsdf.inputs['Roughness'].default_value = 0.7
    bsdf.inputs['Specular IOR Level'].default_value = 0.3
    bsdf.inputs['Sheen Weight'].default_value = 0.6
    bsdf.inputs['Sheen Roughness'].default_value = 0.3
    bsdf.inputs['Sheen Tint'].default_value = [0.114, 0.521, 0.254, 1.0]

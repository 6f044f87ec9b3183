# matfarm: dialect=named blender=5.0
# family: fabric
# name: Natural Linen
# tags: fabric, linen, flax, oatmeal, natural, slub, plain weave, matte
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp_map = nodes.new('ShaderNodeMapping')
    warp_slub = nodes.new('ShaderNodeTexNoise')
    weft_map = nodes.new('ShaderNodeMapping')
    weft_slub = nodes.new('ShaderNodeTexNoise')
    weave = nodes.new('ShaderNodeTexChecker')
    slub = nodes.new('ShaderNodeMix')
    flax_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    slub.data_type = 'FLOAT'

    links.new(coords.outputs['Object'], warp_map.inputs['Vector'])
    links.new(warp_map.outputs['Vector'], warp_slub.inputs['Vector'])
    links.new(coords.outputs['Object'], weft_map.inputs['Vector'])
    links.new(weft_map.outputs['Vector'], weft_slub.inputs['Vector'])
    links.new(coords.outputs['Object'], weave.inputs['Vector'])
    links.new(weave.outputs['Fac'], slub.inputs['Factor'])
    links.new(warp_slub.outputs['Fac'], slub.inputs['A'])
    links.new(weft_slub.outputs['Fac'], slub.inputs['B'])
    links.new(slub.outputs['Result'], flax_ramp.inputs['Fac'])
    links.new(slub.outputs['Result'], bump.inputs['Height'])
    links.new(flax_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp_map.inputs['Scale'].default_value = [45.0, 1.5, 1.0]
    warp_slub.inputs['Scale'].default_value = 2.0
    warp_slub.inputs['Detail'].default_value = 4.0
    warp_slub.inputs['Roughness'].default_value = 0.5
    weft_map.inputs['Scale'].default_value = [1.5, 45.0, 1.0]
    weft_slub.inputs['Scale'].default_value = 2.0
    weft_slub.inputs['Detail'].default_value = 4.0
    weft_slub.inputs['Roughness'].default_value = 0.5
    weave.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    weave.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    weave.inputs['Scale'].default_value = 70.0
    flax_ramp.color_ramp.elements[0].position = 0.35
    flax_ramp.color_ramp.elements[0].color = [0.235, 0.184, 0.093, 1.0]
    flax_ramp.color_ramp.elements[1].position = 0.65
    flax_ramp.color_ramp.elements[1].color = [0.485, 0.397, 0.242, 1.0]
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.25
    bsdf.inputs['Sheen Weight'].default_value = 0.1

# matfarm: dialect=named blender=5.0
# family: fabric
# name: Natural Cotton Canvas
# tags: fabric, canvas, cotton, duck, plain weave, ecru, natural, beige
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp = nodes.new('ShaderNodeTexWave')
    weft = nodes.new('ShaderNodeTexWave')
    weave = nodes.new('ShaderNodeMath')
    thread_map = nodes.new('ShaderNodeMapping')
    slub = nodes.new('ShaderNodeTexNoise')
    cloth = nodes.new('ShaderNodeMath')
    cloth_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    warp.wave_type = 'BANDS'
    warp.wave_profile = 'SIN'
    warp.bands_direction = 'X'
    weft.wave_type = 'BANDS'
    weft.wave_profile = 'SIN'
    weft.bands_direction = 'Y'
    weave.operation = 'MULTIPLY'
    cloth.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], warp.inputs['Vector'])
    links.new(coords.outputs['Object'], weft.inputs['Vector'])
    links.new(warp.outputs['Fac'], weave.inputs['Value'])
    links.new(weft.outputs['Fac'], weave.inputs['Value_001'])
    links.new(coords.outputs['Object'], thread_map.inputs['Vector'])
    links.new(thread_map.outputs['Vector'], slub.inputs['Vector'])
    links.new(slub.outputs['Fac'], cloth.inputs['Value'])
    links.new(weave.outputs['Value'], cloth.inputs['Value_002'])
    links.new(cloth.outputs['Value'], cloth_ramp.inputs['Fac'])
    links.new(weave.outputs['Value'], bump.inputs['Height'])
    links.new(cloth_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp.inputs['Scale'].default_value = 32.0
    warp.inputs['Distortion'].default_value = 0.0
    warp.inputs['Detail'].default_value = 0.0
    warp.inputs['Detail Scale'].default_value = 1.0
    warp.inputs['Detail Roughness'].default_value = 0.5
    weft.inputs['Scale'].default_value = 32.0
    weft.inputs['Distortion'].default_value = 0.0
    weft.inputs['Detail'].default_value = 0.0
    weft.inputs['Detail Scale'].default_value = 1.0
    weft.inputs['Detail Roughness'].default_value = 0.5
    thread_map.inputs['Scale'].default_value = [40.0, 40.0, 1.0]
    slub.inputs['Scale'].default_value = 1.0
    slub.inputs['Detail'].default_value = 3.0
    slub.inputs['Roughness'].default_value = 0.5
    cloth.inputs['Value_001'].default_value = 0.5
    cloth_ramp.color_ramp.elements[0].position = 0.1
    cloth_ramp.color_ramp.elements[0].color = [0.254, 0.202, 0.112, 1.0]
    cloth_ramp.color_ramp.elements[1].position = 0.8
    cloth_ramp.color_ramp.elements[1].color = [0.571, 0.479, 0.296, 1.0]
    bump.inputs['Strength'].default_value = 0.7
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.25
    bsdf.inputs['Sheen Weight'].default_value = 0.1

# matfarm: dialect=named blender=5.0
# family: fabric
# name: Grey Basket Weave Upholstery
# tags: fabric, basket weave, woven, grey, upholstery, hopsack, textured
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    blocks = nodes.new('ShaderNodeTexChecker')
    threads_x = nodes.new('ShaderNodeTexWave')
    threads_y = nodes.new('ShaderNodeTexWave')
    weave = nodes.new('ShaderNodeMix')
    heather = nodes.new('ShaderNodeTexNoise')
    fibre = nodes.new('ShaderNodeMath')
    yarn_ramp = nodes.new('ShaderNodeValToRGB')
    bump = nodes.new('ShaderNodeBump')

    threads_x.wave_type = 'BANDS'
    threads_x.wave_profile = 'SIN'
    threads_x.bands_direction = 'X'
    threads_y.wave_type = 'BANDS'
    threads_y.wave_profile = 'SIN'
    threads_y.bands_direction = 'Y'
    weave.data_type = 'FLOAT'
    fibre.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], blocks.inputs['Vector'])
    links.new(coords.outputs['Object'], threads_x.inputs['Vector'])
    links.new(coords.outputs['Object'], threads_y.inputs['Vector'])
    links.new(blocks.outputs['Fac'], weave.inputs['Factor'])
    links.new(threads_x.outputs['Fac'], weave.inputs['A'])
    links.new(threads_y.outputs['Fac'], weave.inputs['B'])
    links.new(coords.outputs['Object'], heather.inputs['Vector'])
    links.new(heather.outputs['Fac'], fibre.inputs['Value'])
    links.new(weave.outputs['Result'], fibre.inputs['Value_002'])
    links.new(fibre.outputs['Value'], yarn_ramp.inputs['Fac'])
    links.new(weave.outputs['Result'], bump.inputs['Height'])
    links.new(yarn_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    blocks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    blocks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    blocks.inputs['Scale'].default_value = 40.0
    threads_x.inputs['Scale'].default_value = 38.0
    threads_x.inputs['Distortion'].default_value = 0.0
    threads_x.inputs['Detail'].default_value = 0.0
    threads_x.inputs['Detail Scale'].default_value = 1.0
    threads_x.inputs['Detail Roughness'].default_value = 0.5
    threads_y.inputs['Scale'].default_value = 38.0
    threads_y.inputs['Distortion'].default_value = 0.0
    threads_y.inputs['Detail'].default_value = 0.0
    threads_y.inputs['Detail Scale'].default_value = 1.0
    threads_y.inputs['Detail Roughness'].default_value = 0.5
    heather.inputs['Scale'].default_value = 150.0
    heather.inputs['Detail'].default_value = 3.0
    heather.inputs['Roughness'].default_value = 0.5
    fibre.inputs['Value_001'].default_value = 0.4
    yarn_ramp.color_ramp.elements[0].position = 0.15
    yarn_ramp.color_ramp.elements[0].color = [0.028, 0.033, 0.041, 1.0]
    yarn_ramp.color_ramp.elements[1].position = 0.7
    yarn_ramp.color_ramp.elements[1].color = [0.144, 0.165, 0.198, 1.0]
    stop = yarn_ramp.color_ramp.elements.new(1.0)
    stop.color = [0.258, 0.287, 0.328, 1.0]
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.003
    bsdf.inputs['Roughness'].default_value = 0.9
    bsdf.inputs['Specular IOR Level'].default_value = 0.25
    bsdf.inputs['Sheen Weight'].default_value = 0.4

# matfarm: dialect=named blender=5.0
# family: fabric
# name: Navy Rib Knit
# tags: fabric, knit, rib, ribbed, navy, blue, wool, cuff, jumper
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    ribs = nodes.new('ShaderNodeTexWave')
    rows = nodes.new('ShaderNodeTexWave')
    rib = nodes.new('ShaderNodeMath')
    stitch = nodes.new('ShaderNodeMath')
    height = nodes.new('ShaderNodeMath')
    heather = nodes.new('ShaderNodeTexNoise')
    yarn_ramp = nodes.new('ShaderNodeValToRGB')
    shade_ramp = nodes.new('ShaderNodeValToRGB')
    shade_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    ribs.wave_type = 'BANDS'
    ribs.wave_profile = 'SIN'
    ribs.bands_direction = 'X'
    rows.wave_type = 'BANDS'
    rows.wave_profile = 'SIN'
    rows.bands_direction = 'Y'
    rib.operation = 'POWER'
    stitch.operation = 'MULTIPLY_ADD'
    height.operation = 'MULTIPLY'
    shade_mix.data_type = 'RGBA'
    shade_mix.blend_type = 'MULTIPLY'

    links.new(coords.outputs['Object'], ribs.inputs['Vector'])
    links.new(coords.outputs['Object'], rows.inputs['Vector'])
    links.new(ribs.outputs['Fac'], rib.inputs['Value'])
    links.new(rows.outputs['Fac'], stitch.inputs['Value'])
    links.new(rib.outputs['Value'], height.inputs['Value'])
    links.new(stitch.outputs['Value'], height.inputs['Value_001'])
    links.new(coords.outputs['Object'], heather.inputs['Vector'])
    links.new(heather.outputs['Fac'], yarn_ramp.inputs['Fac'])
    links.new(height.outputs['Value'], shade_ramp.inputs['Fac'])
    links.new(yarn_ramp.outputs['Color'], shade_mix.inputs['A'])
    links.new(shade_ramp.outputs['Color'], shade_mix.inputs['B'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(shade_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    ribs.inputs['Scale'].default_value = 15.7
    ribs.inputs['Distortion'].default_value = 0.0
    ribs.inputs['Detail'].default_value = 0.0
    ribs.inputs['Detail Scale'].default_value = 1.0
    ribs.inputs['Detail Roughness'].default_value = 0.5
    rows.inputs['Scale'].default_value = 18.0
    rows.inputs['Distortion'].default_value = 1.0
    rows.inputs['Detail'].default_value = 1.0
    rows.inputs['Detail Scale'].default_value = 1.0
    rows.inputs['Detail Roughness'].default_value = 0.5
    rib.inputs['Value_001'].default_value = 1.5
    stitch.inputs['Value_001'].default_value = 0.3
    stitch.inputs['Value_002'].default_value = 0.7
    heather.inputs['Scale'].default_value = 120.0
    heather.inputs['Detail'].default_value = 3.0
    heather.inputs['Roughness'].default_value = 0.5
    yarn_ramp.color_ramp.elements[0].position = 0.3
    yarn_ramp.color_ramp.elements[0].color = [0.003, 0.006, 0.019, 1.0]
    yarn_ramp.color_ramp.elements[1].position = 0.7
    yarn_ramp.color_ramp.elements[1].color = [0.009, 0.016, 0.05, 1.0]
    shade_ramp.color_ramp.elements[0].position = 0.0
    shade_ramp.color_ramp.elements[0].color = [0.014, 0.014, 0.014, 1.0]
    shade_ramp.color_ramp.elements[1].position = 0.6
    shade_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    shade_mix.inputs['Factor'].default_value = 1.0
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.006
    bsdf.inputs['Roughness'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.2
    bsdf.inputs['Sheen Weight'].default_value = 0.15

# matfarm: dialect=named blender=5.0
# family: ceramic
# name: Celadon Crackle Glaze
# tags: ceramic, glazed, celadon, crackle, craquelure, pale green, glossy, porcelain
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    warp = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    crackle = nodes.new('ShaderNodeTexVoronoi')
    fine_crackle = nodes.new('ShaderNodeTexVoronoi')
    lines = nodes.new('ShaderNodeMapRange')
    fine_lines = nodes.new('ShaderNodeMapRange')
    widen = nodes.new('ShaderNodeMath')
    fine_widen = nodes.new('ShaderNodeMath')
    crack = nodes.new('ShaderNodeMath')
    pool = nodes.new('ShaderNodeTexNoise')
    glaze_ramp = nodes.new('ShaderNodeValToRGB')
    crack_mix = nodes.new('ShaderNodeMix')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'VECTOR'
    crackle.feature = 'DISTANCE_TO_EDGE'
    fine_crackle.feature = 'DISTANCE_TO_EDGE'
    crack.operation = 'MAXIMUM'
    widen.operation = 'MULTIPLY'
    fine_widen.operation = 'MULTIPLY'
    crack_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], warp.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(warp.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], crackle.inputs['Vector'])
    links.new(warp_mix.outputs['Result'], fine_crackle.inputs['Vector'])
    # distances x 10 before the line thresholds: a threshold of 0.12 keeps its lines when
    # augmentation moves it by its smallest step (0.05); 0.012 did not
    links.new(crackle.outputs['Distance'], widen.inputs['Value'])
    links.new(widen.outputs['Value'], lines.inputs['Value'])
    links.new(fine_crackle.outputs['Distance'], fine_widen.inputs['Value'])
    links.new(fine_widen.outputs['Value'], fine_lines.inputs['Value'])
    links.new(lines.outputs['Result'], crack.inputs['Value'])
    links.new(fine_lines.outputs['Result'], crack.inputs['Value_001'])
    links.new(coords.outputs['Object'], pool.inputs['Vector'])
    links.new(pool.outputs['Fac'], glaze_ramp.inputs['Fac'])
    links.new(crack.outputs['Value'], crack_mix.inputs['Factor'])
    links.new(glaze_ramp.outputs['Color'], crack_mix.inputs['A'])
    links.new(crack_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(crack.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    warp.inputs['Scale'].default_value = 8.0
    warp.inputs['Detail'].default_value = 3.0
    warp_mix.inputs['Factor'].default_value = 0.03
    crackle.inputs['Scale'].default_value = 9.0
    fine_crackle.inputs['Scale'].default_value = 22.0
    widen.inputs['Value_001'].default_value = 10.0
    fine_widen.inputs['Value_001'].default_value = 10.0
    lines.inputs['From Min'].default_value = 0.12
    lines.inputs['From Max'].default_value = 0.0
    fine_lines.inputs['From Min'].default_value = 0.2
    fine_lines.inputs['From Max'].default_value = 0.0
    fine_lines.inputs['To Max'].default_value = 0.5
    pool.inputs['Scale'].default_value = 2.5
    pool.inputs['Detail'].default_value = 5.0
    glaze_ramp.color_ramp.elements[0].position = 0.3
    glaze_ramp.color_ramp.elements[0].color = [0.28, 0.4, 0.3, 1.0]
    glaze_ramp.color_ramp.elements[1].position = 0.7
    glaze_ramp.color_ramp.elements[1].color = [0.42, 0.55, 0.44, 1.0]
    crack_mix.inputs['B'].default_value = [0.1, 0.12, 0.1, 1.0]
    bsdf.inputs['Roughness'].default_value = 0.2
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bsdf.inputs['Coat Weight'].default_value = 0.6
    bsdf.inputs['Coat Roughness'].default_value = 0.05
    bsdf.inputs['Subsurface Weight'].default_value = 0.1
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.001

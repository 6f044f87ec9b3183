# matfarm: dialect=named blender=5.0
# family: wood
# name: End Grain Butcher Block
# tags: wood, end grain, butcher block, maple, rings, blocks, oiled, kitchen
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    blocks = nodes.new('ShaderNodeTexBrick')
    corner = nodes.new('ShaderNodeVectorMath')
    local = nodes.new('ShaderNodeVectorMath')
    scatter = nodes.new('ShaderNodeVectorMath')
    centre = nodes.new('ShaderNodeMapping')
    rings = nodes.new('ShaderNodeTexWave')
    pores = nodes.new('ShaderNodeTexNoise')
    ring_ramp = nodes.new('ShaderNodeValToRGB')
    pore_mix = nodes.new('ShaderNodeMix')
    tint_ramp = nodes.new('ShaderNodeValToRGB')
    tint_mix = nodes.new('ShaderNodeMix')
    glue_mix = nodes.new('ShaderNodeMix')
    face = nodes.new('ShaderNodeMath')
    relief = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    corner.operation = 'SNAP'
    local.operation = 'SUBTRACT'
    scatter.operation = 'MULTIPLY_ADD'
    pore_mix.data_type = 'RGBA'
    pore_mix.blend_type = 'MULTIPLY'
    tint_mix.data_type = 'RGBA'
    tint_mix.blend_type = 'MULTIPLY'
    glue_mix.data_type = 'RGBA'
    face.operation = 'SUBTRACT'
    relief.operation = 'MULTIPLY_ADD'
    rings.wave_type = 'RINGS'
    rings.rings_direction = 'SPHERICAL'
    rings.wave_profile = 'SIN'
    blocks.offset = 0.0
    blocks.offset_frequency = 2

    links.new(coords.outputs['Object'], blocks.inputs['Vector'])
    links.new(coords.outputs['Object'], corner.inputs['Vector'])
    links.new(coords.outputs['Object'], local.inputs['Vector'])
    links.new(corner.outputs['Vector'], local.inputs['Vector_001'])
    links.new(blocks.outputs['Color'], scatter.inputs['Vector'])
    links.new(local.outputs['Vector'], scatter.inputs['Vector_002'])
    links.new(scatter.outputs['Vector'], centre.inputs['Vector'])
    links.new(centre.outputs['Vector'], rings.inputs['Vector'])
    links.new(coords.outputs['Object'], pores.inputs['Vector'])
    links.new(rings.outputs['Fac'], ring_ramp.inputs['Fac'])
    links.new(ring_ramp.outputs['Color'], pore_mix.inputs['A'])
    links.new(pores.outputs['Color'], pore_mix.inputs['B'])
    links.new(blocks.outputs['Color'], tint_ramp.inputs['Fac'])
    links.new(pore_mix.outputs['Result'], tint_mix.inputs['A'])
    links.new(tint_ramp.outputs['Color'], tint_mix.inputs['B'])
    links.new(blocks.outputs['Fac'], glue_mix.inputs['Factor'])
    links.new(tint_mix.outputs['Result'], glue_mix.inputs['A'])
    links.new(glue_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(blocks.outputs['Fac'], face.inputs['Value_001'])
    links.new(pores.outputs['Fac'], relief.inputs['Value'])
    links.new(face.outputs['Value'], relief.inputs['Value_002'])
    links.new(relief.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    blocks.inputs['Scale'].default_value = 1.0
    blocks.inputs['Brick Width'].default_value = 0.08
    blocks.inputs['Row Height'].default_value = 0.08
    blocks.inputs['Mortar Size'].default_value = 0.002
    blocks.inputs['Mortar Smooth'].default_value = 0.0
    blocks.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    blocks.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    blocks.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    corner.inputs['Vector_001'].default_value = [0.08, 0.08, 1.0]
    scatter.inputs['Vector_001'].default_value = [0.3, -0.24, 0.0]
    centre.inputs['Location'].default_value = [-0.12, 0.16, 0.0]
    rings.inputs['Scale'].default_value = 9.0
    rings.inputs['Distortion'].default_value = 2.0
    rings.inputs['Detail'].default_value = 3.0
    rings.inputs['Detail Scale'].default_value = 3.0
    pores.inputs['Scale'].default_value = 150.0
    pores.inputs['Detail'].default_value = 2.0
    ring_ramp.color_ramp.elements[0].position = 0.2
    ring_ramp.color_ramp.elements[0].color = [0.55, 0.36, 0.18, 1.0]
    ring_ramp.color_ramp.elements[1].position = 0.8
    ring_ramp.color_ramp.elements[1].color = [0.3, 0.16, 0.06, 1.0]
    pore_mix.inputs['Factor'].default_value = 0.3
    tint_ramp.color_ramp.elements[0].color = [0.5, 0.4, 0.33, 1.0]
    tint_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    tint_mix.inputs['Factor'].default_value = 1.0
    glue_mix.inputs['B'].default_value = [0.12, 0.07, 0.03, 1.0]
    face.inputs['Value'].default_value = 1.0
    relief.inputs['Value_001'].default_value = 0.2
    bsdf.inputs['Roughness'].default_value = 0.55
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.002

# matfarm: dialect=named blender=5.0
# family: fabric
# name: Leopard Print
# tags: fabric, animal print, leopard, rosettes, spots, tan, black, faux fur
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    drift = nodes.new('ShaderNodeTexNoise')
    warp_mix = nodes.new('ShaderNodeMix')
    spots = nodes.new('ShaderNodeTexVoronoi')
    inner = nodes.new('ShaderNodeMapRange')
    outer = nodes.new('ShaderNodeMapRange')
    ring = nodes.new('ShaderNodeMath')
    breaks = nodes.new('ShaderNodeTexNoise')
    gap = nodes.new('ShaderNodeMapRange')
    rosette = nodes.new('ShaderNodeMath')
    centre_mix = nodes.new('ShaderNodeMix')
    ring_mix = nodes.new('ShaderNodeMix')
    fur = nodes.new('ShaderNodeTexNoise')
    bump = nodes.new('ShaderNodeBump')

    warp_mix.data_type = 'RGBA'
    warp_mix.blend_type = 'LINEAR_LIGHT'
    ring.operation = 'SUBTRACT'
    rosette.operation = 'MULTIPLY'
    centre_mix.data_type = 'RGBA'
    ring_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], drift.inputs['Vector'])
    links.new(coords.outputs['Object'], warp_mix.inputs['A'])
    links.new(drift.outputs['Color'], warp_mix.inputs['B'])
    links.new(warp_mix.outputs['Result'], spots.inputs['Vector'])
    links.new(spots.outputs['Distance'], inner.inputs['Value'])
    links.new(spots.outputs['Distance'], outer.inputs['Value'])
    links.new(outer.outputs['Result'], ring.inputs['Value'])
    links.new(inner.outputs['Result'], ring.inputs['Value_001'])
    links.new(warp_mix.outputs['Result'], breaks.inputs['Vector'])
    links.new(breaks.outputs['Fac'], gap.inputs['Value'])
    links.new(ring.outputs['Value'], rosette.inputs['Value'])
    links.new(gap.outputs['Result'], rosette.inputs['Value_001'])
    links.new(inner.outputs['Result'], centre_mix.inputs['Factor'])
    links.new(rosette.outputs['Value'], ring_mix.inputs['Factor'])
    links.new(centre_mix.outputs['Result'], ring_mix.inputs['A'])
    links.new(coords.outputs['Object'], fur.inputs['Vector'])
    links.new(fur.outputs['Fac'], bump.inputs['Height'])
    links.new(ring_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    drift.inputs['Scale'].default_value = 6.0
    drift.inputs['Detail'].default_value = 3.0
    drift.inputs['Roughness'].default_value = 0.5
    warp_mix.inputs['Factor'].default_value = 0.05
    spots.inputs['Scale'].default_value = 7.0
    spots.inputs['Randomness'].default_value = 0.8
    inner.inputs['From Min'].default_value = 0.2
    inner.inputs['From Max'].default_value = 0.24
    inner.inputs['To Min'].default_value = 1.0
    inner.inputs['To Max'].default_value = 0.0
    outer.inputs['From Min'].default_value = 0.38
    outer.inputs['From Max'].default_value = 0.42
    outer.inputs['To Min'].default_value = 1.0
    outer.inputs['To Max'].default_value = 0.0
    breaks.inputs['Scale'].default_value = 30.0
    breaks.inputs['Detail'].default_value = 2.0
    breaks.inputs['Roughness'].default_value = 0.5
    gap.inputs['From Min'].default_value = 0.36
    gap.inputs['From Max'].default_value = 0.42
    gap.inputs['To Min'].default_value = 0.0
    gap.inputs['To Max'].default_value = 1.0
    centre_mix.inputs['A'].default_value = [0.485, 0.231, 0.056, 1.0]
    centre_mix.inputs['B'].default_value = [0.254, 0.068, 0.012, 1.0]
    ring_mix.inputs['B'].default_value = [0.006, 0.003, 0.002, 1.0]
    fur.inputs['Scale'].default_value = 300.0
    fur.inputs['Detail'].default_value = 4.0
    fur.inputs['Roughness'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.2
    bump.inputs['Distance'].default_value = 0.002
    bsdf.inputs['Roughness'].default_value = 0.85
    bsdf.inputs['Specular IOR Level'].default_value = 0.25
    bsdf.inputs['Sheen Weight'].default_value = 0.6

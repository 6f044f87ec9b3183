# matfarm: dialect=named blender=5.0
# family: metal
# name: Chipped Blue Paint on Steel
# tags: metal, painted, chipped, blue, worn, steel, bare metal, industrial, door
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    cells = nodes.new('ShaderNodeTexVoronoi')
    warp = nodes.new('ShaderNodeMix')
    wear = nodes.new('ShaderNodeTexNoise')
    chip = nodes.new('ShaderNodeMapRange')
    paint_tone = nodes.new('ShaderNodeTexNoise')
    paint_ramp = nodes.new('ShaderNodeValToRGB')
    surface = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    edge = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    cells.feature = 'F1'
    warp.data_type = 'VECTOR'
    surface.data_type = 'RGBA'
    edge.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], cells.inputs['Vector'])
    links.new(coords.outputs['Object'], warp.inputs['A'])
    links.new(cells.outputs['Color'], warp.inputs['B'])
    links.new(warp.outputs['Result'], wear.inputs['Vector'])
    links.new(wear.outputs['Fac'], chip.inputs['Value'])
    links.new(coords.outputs['Object'], paint_tone.inputs['Vector'])
    links.new(paint_tone.outputs['Fac'], paint_ramp.inputs['Fac'])
    links.new(chip.outputs['Result'], surface.inputs['Factor'])
    links.new(paint_ramp.outputs['Color'], surface.inputs['A'])
    links.new(surface.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(chip.outputs['Result'], bsdf.inputs['Metallic'])
    links.new(chip.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(chip.outputs['Result'], edge.inputs['Value_001'])
    links.new(edge.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    cells.inputs['Scale'].default_value = 30.0
    warp.inputs['Factor'].default_value = 0.08
    wear.inputs['Scale'].default_value = 5.0
    wear.inputs['Detail'].default_value = 12.0
    wear.inputs['Roughness'].default_value = 0.7
    chip.inputs['From Min'].default_value = 0.57
    chip.inputs['From Max'].default_value = 0.59
    paint_tone.inputs['Scale'].default_value = 3.0
    paint_tone.inputs['Detail'].default_value = 5.0
    paint_ramp.color_ramp.elements[0].position = 0.3
    paint_ramp.color_ramp.elements[0].color = [0.008, 0.035, 0.14, 1.0]
    paint_ramp.color_ramp.elements[1].position = 0.7
    paint_ramp.color_ramp.elements[1].color = [0.014, 0.06, 0.22, 1.0]
    surface.inputs['B'].default_value = [0.52, 0.52, 0.53, 1.0]
    rough.inputs['To Min'].default_value = 0.42
    rough.inputs['To Max'].default_value = 0.3
    edge.inputs['Value'].default_value = 1.0
    bsdf.inputs['Specular IOR Level'].default_value = 0.5
    bump.inputs['Strength'].default_value = 0.5
    bump.inputs['Distance'].default_value = 0.002

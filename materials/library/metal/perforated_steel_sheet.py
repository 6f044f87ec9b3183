# matfarm: dialect=named blender=5.0
# family: metal
# name: Perforated Steel Sheet
# tags: metal, steel, perforated, round holes, grid, grey, punched, sheet, industrial
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    holes = nodes.new('ShaderNodeTexVoronoi')
    hole_mask = nodes.new('ShaderNodeMapRange')
    sheen = nodes.new('ShaderNodeTexNoise')
    steel_ramp = nodes.new('ShaderNodeValToRGB')
    hole_mix = nodes.new('ShaderNodeMix')
    metal_amt = nodes.new('ShaderNodeMath')
    rough = nodes.new('ShaderNodeMapRange')
    rim = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    holes.feature = 'F1'
    holes.distance = 'EUCLIDEAN'
    hole_mix.data_type = 'RGBA'
    metal_amt.operation = 'SUBTRACT'

    links.new(coords.outputs['Object'], holes.inputs['Vector'])
    links.new(coords.outputs['Object'], sheen.inputs['Vector'])
    links.new(holes.outputs['Distance'], hole_mask.inputs['Value'])
    links.new(sheen.outputs['Fac'], steel_ramp.inputs['Fac'])
    links.new(hole_mask.outputs['Result'], hole_mix.inputs['Factor'])
    links.new(steel_ramp.outputs['Color'], hole_mix.inputs['A'])
    links.new(hole_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(hole_mask.outputs['Result'], metal_amt.inputs['Value_001'])
    links.new(metal_amt.outputs['Value'], bsdf.inputs['Metallic'])
    links.new(sheen.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(holes.outputs['Distance'], rim.inputs['Value'])
    links.new(rim.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    holes.inputs['Scale'].default_value = 17.0
    holes.inputs['Randomness'].default_value = 0.0
    hole_mask.inputs['From Min'].default_value = 0.33
    hole_mask.inputs['From Max'].default_value = 0.31
    sheen.inputs['Scale'].default_value = 2.0
    sheen.inputs['Detail'].default_value = 6.0
    steel_ramp.color_ramp.elements[0].position = 0.3
    steel_ramp.color_ramp.elements[0].color = [0.5, 0.51, 0.53, 1.0]
    steel_ramp.color_ramp.elements[1].position = 0.7
    steel_ramp.color_ramp.elements[1].color = [0.7, 0.71, 0.72, 1.0]
    hole_mix.inputs['B'].default_value = [0.01, 0.01, 0.01, 1.0]
    metal_amt.inputs['Value'].default_value = 1.0
    rough.inputs['To Min'].default_value = 0.3
    rough.inputs['To Max'].default_value = 0.45
    rim.inputs['From Min'].default_value = 0.3
    rim.inputs['From Max'].default_value = 0.4
    bsdf.inputs['Anisotropic'].default_value = 0.3
    bump.inputs['Strength'].default_value = 0.6
    bump.inputs['Distance'].default_value = 0.002

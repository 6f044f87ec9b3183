# matfarm: dialect=named blender=5.0
# family: metal
# name: Diamond Tread Plate
# tags: metal, aluminium, tread plate, diamond plate, checker plate, raised lugs, silver, industrial
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    grid = nodes.new('ShaderNodeMapping')
    cell = nodes.new('ShaderNodeVectorMath')
    local = nodes.new('ShaderNodeVectorMath')
    along = nodes.new('ShaderNodeVectorMath')
    across = nodes.new('ShaderNodeVectorMath')
    along_sq = nodes.new('ShaderNodeMath')
    across_sq = nodes.new('ShaderNodeMath')
    thin_a = nodes.new('ShaderNodeMath')
    lug_a = nodes.new('ShaderNodeMath')
    thin_b = nodes.new('ShaderNodeMath')
    lug_b = nodes.new('ShaderNodeMath')
    parity = nodes.new('ShaderNodeTexChecker')
    pick = nodes.new('ShaderNodeMix')
    lug = nodes.new('ShaderNodeMapRange')
    scuff = nodes.new('ShaderNodeTexNoise')
    metal_ramp = nodes.new('ShaderNodeValToRGB')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    cell.operation = 'FRACTION'
    local.operation = 'SUBTRACT'
    along.operation = 'DOT_PRODUCT'
    across.operation = 'DOT_PRODUCT'
    along_sq.operation = 'MULTIPLY'
    across_sq.operation = 'MULTIPLY'
    thin_a.operation = 'MULTIPLY'
    lug_a.operation = 'MULTIPLY_ADD'
    thin_b.operation = 'MULTIPLY'
    lug_b.operation = 'MULTIPLY_ADD'
    pick.data_type = 'FLOAT'

    links.new(coords.outputs['Object'], grid.inputs['Vector'])
    links.new(grid.outputs['Vector'], cell.inputs['Vector'])
    links.new(cell.outputs['Vector'], local.inputs['Vector'])
    links.new(local.outputs['Vector'], along.inputs['Vector'])
    links.new(local.outputs['Vector'], across.inputs['Vector'])
    links.new(along.outputs['Value'], along_sq.inputs['Value'])
    links.new(along.outputs['Value'], along_sq.inputs['Value_001'])
    links.new(across.outputs['Value'], across_sq.inputs['Value'])
    links.new(across.outputs['Value'], across_sq.inputs['Value_001'])
    links.new(across_sq.outputs['Value'], thin_a.inputs['Value'])
    links.new(along_sq.outputs['Value'], lug_a.inputs['Value'])
    links.new(thin_a.outputs['Value'], lug_a.inputs['Value_002'])
    links.new(along_sq.outputs['Value'], thin_b.inputs['Value'])
    links.new(across_sq.outputs['Value'], lug_b.inputs['Value'])
    links.new(thin_b.outputs['Value'], lug_b.inputs['Value_002'])
    links.new(grid.outputs['Vector'], parity.inputs['Vector'])
    links.new(parity.outputs['Fac'], pick.inputs['Factor'])
    links.new(lug_a.outputs['Value'], pick.inputs['A'])
    links.new(lug_b.outputs['Value'], pick.inputs['B'])
    links.new(pick.outputs['Result'], lug.inputs['Value'])
    links.new(coords.outputs['Object'], scuff.inputs['Vector'])
    links.new(scuff.outputs['Fac'], metal_ramp.inputs['Fac'])
    links.new(metal_ramp.outputs['Color'], bsdf.inputs['Base Color'])
    links.new(scuff.outputs['Fac'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(lug.outputs['Result'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    grid.inputs['Scale'].default_value = [14.0, 14.0, 1.0]
    local.inputs['Vector_001'].default_value = [0.5, 0.5, 0.0]
    along.inputs['Vector_001'].default_value = [0.707, 0.707, 0.0]
    across.inputs['Vector_001'].default_value = [-0.707, 0.707, 0.0]
    thin_a.inputs['Value_001'].default_value = 90.0
    lug_a.inputs['Value_001'].default_value = 6.0
    thin_b.inputs['Value_001'].default_value = 90.0
    lug_b.inputs['Value_001'].default_value = 6.0
    parity.inputs['Scale'].default_value = 1.0
    lug.inputs['From Min'].default_value = 1.0
    lug.inputs['From Max'].default_value = 0.6
    scuff.inputs['Scale'].default_value = 3.0
    scuff.inputs['Detail'].default_value = 8.0
    metal_ramp.color_ramp.elements[0].position = 0.3
    metal_ramp.color_ramp.elements[0].color = [0.34, 0.35, 0.36, 1.0]
    metal_ramp.color_ramp.elements[1].position = 0.7
    metal_ramp.color_ramp.elements[1].color = [0.5, 0.51, 0.52, 1.0]
    rough.inputs['To Min'].default_value = 0.3
    rough.inputs['To Max'].default_value = 0.42
    bsdf.inputs['Metallic'].default_value = 1.0
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.012

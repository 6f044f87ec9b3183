# matfarm: dialect=named blender=5.0
# family: metal
# name: Scratched Steel Plate
# tags: metal, steel, plate, scratched, scuffed, grey, worn, satin, industrial
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    dir_a = nodes.new('ShaderNodeMapping')
    dir_b = nodes.new('ShaderNodeMapping')
    lines_a = nodes.new('ShaderNodeTexNoise')
    lines_b = nodes.new('ShaderNodeTexNoise')
    ridge_a = nodes.new('ShaderNodeValToRGB')
    ridge_b = nodes.new('ShaderNodeValToRGB')
    scratches = nodes.new('ShaderNodeMath')
    smudge = nodes.new('ShaderNodeTexNoise')
    steel_ramp = nodes.new('ShaderNodeValToRGB')
    marked = nodes.new('ShaderNodeMix')
    rough_base = nodes.new('ShaderNodeMapRange')
    rough = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    dir_a.vector_type = 'TEXTURE'
    dir_b.vector_type = 'TEXTURE'
    scratches.operation = 'MAXIMUM'
    marked.data_type = 'RGBA'
    rough.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], dir_a.inputs['Vector'])
    links.new(coords.outputs['Object'], dir_b.inputs['Vector'])
    links.new(dir_a.outputs['Vector'], lines_a.inputs['Vector'])
    links.new(dir_b.outputs['Vector'], lines_b.inputs['Vector'])
    links.new(lines_a.outputs['Fac'], ridge_a.inputs['Fac'])
    links.new(lines_b.outputs['Fac'], ridge_b.inputs['Fac'])
    links.new(ridge_a.outputs['Color'], scratches.inputs['Value'])
    links.new(ridge_b.outputs['Color'], scratches.inputs['Value_001'])
    links.new(coords.outputs['Object'], smudge.inputs['Vector'])
    links.new(smudge.outputs['Fac'], steel_ramp.inputs['Fac'])
    links.new(scratches.outputs['Value'], marked.inputs['Factor'])
    links.new(steel_ramp.outputs['Color'], marked.inputs['A'])
    links.new(marked.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(smudge.outputs['Fac'], rough_base.inputs['Value'])
    links.new(scratches.outputs['Value'], rough.inputs['Value'])
    links.new(rough_base.outputs['Result'], rough.inputs['Value_002'])
    links.new(rough.outputs['Value'], bsdf.inputs['Roughness'])
    links.new(scratches.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    dir_a.inputs['Rotation'].default_value = [0.0, 0.0, 0.4]
    dir_a.inputs['Scale'].default_value = [3.3, 0.11, 1.0]
    dir_b.inputs['Rotation'].default_value = [0.0, 0.0, -0.9]
    dir_b.inputs['Scale'].default_value = [4.0, 0.17, 1.0]
    lines_a.inputs['Scale'].default_value = 3.0
    lines_a.inputs['Detail'].default_value = 6.0
    lines_b.inputs['Scale'].default_value = 2.5
    lines_b.inputs['Detail'].default_value = 6.0
    ridge_a.color_ramp.elements[0].position = 0.495
    ridge_a.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    ridge_a.color_ramp.elements[1].position = 0.505
    ridge_a.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    stop = ridge_a.color_ramp.elements.new(0.5)
    stop.color = [1.0, 1.0, 1.0, 1.0]
    ridge_b.color_ramp.elements[0].position = 0.496
    ridge_b.color_ramp.elements[0].color = [0.0, 0.0, 0.0, 1.0]
    ridge_b.color_ramp.elements[1].position = 0.504
    ridge_b.color_ramp.elements[1].color = [0.0, 0.0, 0.0, 1.0]
    stop = ridge_b.color_ramp.elements.new(0.5)
    stop.color = [0.7, 0.7, 0.7, 1.0]
    smudge.inputs['Scale'].default_value = 3.0
    smudge.inputs['Detail'].default_value = 8.0
    steel_ramp.color_ramp.elements[0].position = 0.3
    steel_ramp.color_ramp.elements[0].color = [0.17, 0.175, 0.18, 1.0]
    steel_ramp.color_ramp.elements[1].position = 0.7
    steel_ramp.color_ramp.elements[1].color = [0.27, 0.275, 0.28, 1.0]
    marked.inputs['B'].default_value = [0.5, 0.5, 0.52, 1.0]
    rough_base.inputs['To Min'].default_value = 0.3
    rough_base.inputs['To Max'].default_value = 0.45
    rough.inputs['Value_001'].default_value = 0.2
    bsdf.inputs['Metallic'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.3
    bump.inputs['Distance'].default_value = -0.0005

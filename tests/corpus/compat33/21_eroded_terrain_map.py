# covers: ShaderNodeTexMusgrave(HETERO_TERRAIN 2D, Offset/Dimension/Detail set), ShaderNodeVectorCurve(points edited + new), ShaderNodeFloatCurve(points.new), ShaderNodeRGBCurve(curves[3] and curves[0]), ShaderNodeValToRGB(extra stops), ShaderNodeTexCoord(Generated), ShaderNodeMath(MULTIPLY), ShaderNodeBump(Distance set), Principled Roughness 9 / Normal 22
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    rgb_curves = nodes.new('ShaderNodeRGBCurve')
    colorramp = nodes.new('ShaderNodeValToRGB')
    float_curve = nodes.new('ShaderNodeFloatCurve')
    multiply = nodes.new('ShaderNodeMath')
    musgrave_texture = nodes.new('ShaderNodeTexMusgrave')
    vector_curves = nodes.new('ShaderNodeVectorCurve')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    bump = nodes.new('ShaderNodeBump')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(rgb_curves.outputs[0], principled_bsdf.inputs[0])
    links.new(bump.outputs[0], principled_bsdf.inputs[22])
    links.new(colorramp.outputs[0], rgb_curves.inputs[1])
    links.new(float_curve.outputs[0], colorramp.inputs[0])
    links.new(multiply.outputs[0], float_curve.inputs[1])
    links.new(musgrave_texture.outputs[0], multiply.inputs[0])
    links.new(vector_curves.outputs[0], musgrave_texture.inputs[0])
    links.new(texture_coordinate.outputs[0], vector_curves.inputs[1])
    links.new(float_curve.outputs[0], bump.inputs[2])

    # Set parameters for each node
    principled_bsdf.inputs[9].default_value = 0.9
    rgb_curves.mapping.curves[0].points[1].location = [0.4, 0.45]
    rgb_curves.mapping.curves[0].points.new(1.0, 1.0)
    rgb_curves.mapping.curves[3].points[0].location = [0.0, 0.05]
    rgb_curves.mapping.curves[3].points[1].location = [0.5, 0.62]
    rgb_curves.mapping.curves[3].points.new(1.0, 1.0)
    colorramp.color_ramp.elements[0].color = [0.05, 0.12, 0.3, 1.0]
    colorramp.color_ramp.elements[1].position = 0.3
    colorramp.color_ramp.elements[1].color = [0.2, 0.35, 0.1, 1.0]
    colorramp.color_ramp.elements.new(0.6)
    colorramp.color_ramp.elements[2].color = [0.4, 0.3, 0.18, 1.0]
    colorramp.color_ramp.elements.new(1.0)
    colorramp.color_ramp.elements[3].color = [0.95, 0.95, 0.97, 1.0]
    float_curve.mapping.curves[0].points[1].location = [0.3, 0.15]
    float_curve.mapping.curves[0].points.new(0.7, 0.8)
    float_curve.mapping.curves[0].points.new(1.0, 1.0)
    multiply.inputs[1].default_value = 0.3
    multiply.operation = 'MULTIPLY'
    musgrave_texture.inputs[2].default_value = 3.0
    musgrave_texture.inputs[3].default_value = 9.0
    musgrave_texture.inputs[4].default_value = 1.1
    musgrave_texture.inputs[6].default_value = 0.6
    musgrave_texture.musgrave_dimensions = '2D'
    musgrave_texture.musgrave_type = 'HETERO_TERRAIN'
    vector_curves.mapping.curves[0].points[1].location = [0.2, 0.5]
    vector_curves.mapping.curves[0].points.new(1.0, 1.0)
    vector_curves.mapping.curves[1].points[1].location = [1.0, 0.6]
    bump.inputs[0].default_value = 0.4
    bump.inputs[1].default_value = 0.3

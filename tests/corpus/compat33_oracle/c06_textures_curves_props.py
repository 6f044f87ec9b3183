# covers: Voronoi SMOOTH_F1/MINKOWSKI/F2/DISTANCE_TO_EDGE/N_SPHERE_RADIUS (W and Radius outputs), Wave SAW/RINGS profile, Magic, Brick, White Noise 4D, Gradient, Map Range FLOAT_VECTOR/SMOOTHERSTEP, Vector Math, Vector Rotate, ColorRamp HSV/B_SPLINE, RGB Curves, Float Curve, Vector Curves, Attribute, UV Map, Object Info, node label, muted node, Value output
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    material_output = nodes.new('ShaderNodeOutputMaterial')
    emission = nodes.new('ShaderNodeEmission')
    voronoi = nodes.new('ShaderNodeTexVoronoi')
    voronoi_1 = nodes.new('ShaderNodeTexVoronoi')
    voronoi_2 = nodes.new('ShaderNodeTexVoronoi')
    voronoi_3 = nodes.new('ShaderNodeTexVoronoi')
    wave = nodes.new('ShaderNodeTexWave')
    magic = nodes.new('ShaderNodeTexMagic')
    brick = nodes.new('ShaderNodeTexBrick')
    white_noise = nodes.new('ShaderNodeTexWhiteNoise')
    gradient = nodes.new('ShaderNodeTexGradient')
    map_range = nodes.new('ShaderNodeMapRange')
    map_range_1 = nodes.new('ShaderNodeMapRange')
    vector_math = nodes.new('ShaderNodeVectorMath')
    vector_rotate = nodes.new('ShaderNodeVectorRotate')
    colorramp = nodes.new('ShaderNodeValToRGB')
    rgb_curves = nodes.new('ShaderNodeRGBCurve')
    float_curve = nodes.new('ShaderNodeFloatCurve')
    vector_curves = nodes.new('ShaderNodeVectorCurve')
    attribute = nodes.new('ShaderNodeAttribute')
    uv_map = nodes.new('ShaderNodeUVMap')
    object_info = nodes.new('ShaderNodeObjectInfo')
    value = nodes.new('ShaderNodeValue')
    math = nodes.new('ShaderNodeMath')

    links.new(emission.outputs[0], material_output.inputs[0])
    links.new(rgb_curves.outputs[0], emission.inputs[0])
    links.new(colorramp.outputs[0], rgb_curves.inputs[1])
    links.new(float_curve.outputs[0], colorramp.inputs[0])
    links.new(map_range.outputs[0], float_curve.inputs[1])
    links.new(voronoi.outputs[0], map_range.inputs[0])
    links.new(voronoi_1.outputs[3], math.inputs[0])
    links.new(voronoi_2.outputs[0], math.inputs[1])
    links.new(voronoi_3.outputs[4], emission.inputs[1])
    links.new(math.outputs[0], voronoi.inputs[3])
    links.new(vector_curves.outputs[0], voronoi.inputs[0])
    links.new(vector_rotate.outputs[0], vector_curves.inputs[1])
    links.new(vector_math.outputs[0], vector_rotate.inputs[0])
    links.new(uv_map.outputs[0], vector_math.inputs[0])
    links.new(map_range_1.outputs[1], vector_math.inputs[1])
    links.new(object_info.outputs[5], map_range_1.inputs[6])
    links.new(attribute.outputs[2], wave.inputs[1])
    links.new(wave.outputs[0], magic.inputs[1])
    links.new(magic.outputs[0], brick.inputs[1])
    links.new(brick.outputs[1], white_noise.inputs[1])
    links.new(white_noise.outputs[0], gradient.inputs[0])
    links.new(value.outputs[0], voronoi_2.inputs[5])

    voronoi.feature = 'SMOOTH_F1'
    voronoi.distance = 'MINKOWSKI'
    voronoi.inputs[2].default_value = 7.0
    voronoi.inputs[4].default_value = 1.5
    voronoi_1.voronoi_dimensions = '4D'
    voronoi_1.feature = 'F2'
    voronoi_1.inputs[1].default_value = 0.4
    voronoi_2.feature = 'DISTANCE_TO_EDGE'
    voronoi_2.voronoi_dimensions = '2D'
    voronoi_3.feature = 'N_SPHERE_RADIUS'
    voronoi_3.inputs[5].default_value = 0.7
    wave.wave_type = 'RINGS'
    wave.rings_direction = 'SPHERICAL'
    wave.wave_profile = 'SAW'
    wave.inputs[3].default_value = 2.0
    wave.inputs[6].default_value = 0.3
    magic.turbulence_depth = 4
    magic.inputs[2].default_value = 1.7
    brick.offset = 0.3
    brick.squash = 1.4
    brick.squash_frequency = 3
    white_noise.noise_dimensions = '4D'
    gradient.gradient_type = 'DIAGONAL'
    map_range.interpolation_type = 'SMOOTHERSTEP'
    map_range.clamp = False
    map_range.inputs[2].default_value = 0.8
    map_range_1.data_type = 'FLOAT_VECTOR'
    map_range_1.interpolation_type = 'STEPPED'
    map_range_1.inputs[11].default_value = [2.0, 2.0, 1.0]
    vector_math.operation = 'CROSS_PRODUCT'
    vector_rotate.rotation_type = 'EULER_XYZ'
    vector_rotate.inputs[4].default_value = [0.1, 0.2, 0.3]
    colorramp.color_ramp.color_mode = 'HSV'
    colorramp.color_ramp.hue_interpolation = 'FAR'
    colorramp.color_ramp.elements.new(0.5)
    colorramp.color_ramp.elements[1].color = [0.2, 0.9, 0.4, 1.0]
    rgb_curves.mapping.curves[3].points.new(0.5, 0.7)
    rgb_curves.mapping.curves[0].points[1].location = (1.0, 0.8)
    rgb_curves.mapping.update()
    float_curve.mapping.curves[0].points.new(0.3, 0.6)
    float_curve.mapping.use_clip = False
    vector_curves.mapping.curves[1].points.new(0.2, -0.4)
    attribute.attribute_name = 'Col'
    attribute.attribute_type = 'INSTANCER'
    uv_map.uv_map = 'UVMap'
    uv_map.from_instancer = True
    value.outputs[0].default_value = 0.45
    value.label = 'randomness'
    math.operation = 'PINGPONG'
    math.mute = True

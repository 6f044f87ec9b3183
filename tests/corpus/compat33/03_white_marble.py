# covers: ShaderNodeTexNoise(Distortion 5 set), ShaderNodeMath(MULTIPLY), ShaderNodeTexWave(Distortion linked), ShaderNodeValToRGB(EASE, extra stops), ShaderNodeTexCoord(Object), Principled Subsurface 1 / Subsurface Radius 2 / Subsurface Color 3 / Specular 7 / Roughness 9, subsurface_method RANDOM_WALK_FIXED_RADIUS
import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    material_output = nodes.new('ShaderNodeOutputMaterial')
    principled_bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    colorramp = nodes.new('ShaderNodeValToRGB')
    wave_texture = nodes.new('ShaderNodeTexWave')
    texture_coordinate = nodes.new('ShaderNodeTexCoord')
    multiply = nodes.new('ShaderNodeMath')
    noise_texture = nodes.new('ShaderNodeTexNoise')

    # Create links to connect nodes
    links.new(principled_bsdf.outputs[0], material_output.inputs[0])
    links.new(colorramp.outputs[0], principled_bsdf.inputs[0])
    links.new(colorramp.outputs[0], principled_bsdf.inputs[3])
    links.new(wave_texture.outputs[1], colorramp.inputs[0])
    links.new(texture_coordinate.outputs[3], wave_texture.inputs[0])
    links.new(multiply.outputs[0], wave_texture.inputs[2])
    links.new(noise_texture.outputs[0], multiply.inputs[0])
    links.new(texture_coordinate.outputs[3], noise_texture.inputs[0])

    # Set parameters for each node
    principled_bsdf.inputs[1].default_value = 0.15
    principled_bsdf.inputs[2].default_value = [0.6, 0.5, 0.4]
    principled_bsdf.inputs[7].default_value = 0.6
    principled_bsdf.inputs[9].default_value = 0.12
    principled_bsdf.subsurface_method = 'RANDOM_WALK_FIXED_RADIUS'
    colorramp.color_ramp.interpolation = 'EASE'
    colorramp.color_ramp.elements[0].color = [0.92, 0.91, 0.88, 1.0]
    colorramp.color_ramp.elements[1].position = 0.82
    colorramp.color_ramp.elements[1].color = [0.85, 0.84, 0.8, 1.0]
    colorramp.color_ramp.elements.new(0.9)
    colorramp.color_ramp.elements[2].color = [0.35, 0.34, 0.33, 1.0]
    colorramp.color_ramp.elements.new(0.97)
    colorramp.color_ramp.elements[3].color = [0.12, 0.12, 0.13, 1.0]
    wave_texture.inputs[1].default_value = 1.2
    wave_texture.inputs[3].default_value = 8.0
    wave_texture.inputs[4].default_value = 1.8
    wave_texture.inputs[5].default_value = 0.62
    wave_texture.bands_direction = 'DIAGONAL'
    wave_texture.wave_profile = 'TRI'
    multiply.inputs[1].default_value = 9.0
    multiply.operation = 'MULTIPLY'
    noise_texture.inputs[2].default_value = 2.5
    noise_texture.inputs[3].default_value = 10.0
    noise_texture.inputs[4].default_value = 0.6
    noise_texture.inputs[5].default_value = 1.5

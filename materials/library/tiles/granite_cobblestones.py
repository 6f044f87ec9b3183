# matfarm: dialect=named blender=5.0
# family: tiles
# name: Granite Cobblestones
# tags: tiles, cobblestones, setts, granite, grey, rounded, street, paving, old town, dark joints
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    wobble = nodes.new('ShaderNodeTexNoise')
    warp = nodes.new('ShaderNodeMix')
    setts = nodes.new('ShaderNodeTexBrick')
    crown = nodes.new('ShaderNodeMath')
    stone_ramp = nodes.new('ShaderNodeValToRGB')
    grain = nodes.new('ShaderNodeTexVoronoi')
    grain_ramp = nodes.new('ShaderNodeValToRGB')
    grain_mix = nodes.new('ShaderNodeMix')
    joint_mask = nodes.new('ShaderNodeMapRange')
    joint_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    bump = nodes.new('ShaderNodeBump')

    warp.data_type = 'VECTOR'
    setts.offset = 0.5
    setts.offset_frequency = 2
    crown.operation = 'SUBTRACT'
    grain.feature = 'F1'
    grain_mix.data_type = 'RGBA'
    grain_mix.blend_type = 'MULTIPLY'
    joint_mix.data_type = 'RGBA'

    links.new(coords.outputs['Object'], wobble.inputs['Vector'])
    links.new(coords.outputs['Object'], warp.inputs['A'])
    links.new(wobble.outputs['Color'], warp.inputs['B'])
    links.new(warp.outputs['Result'], setts.inputs['Vector'])
    links.new(setts.outputs['Fac'], crown.inputs['Value_001'])
    links.new(setts.outputs['Color'], stone_ramp.inputs['Fac'])
    links.new(coords.outputs['Object'], grain.inputs['Vector'])
    links.new(grain.outputs['Color'], grain_ramp.inputs['Fac'])
    links.new(stone_ramp.outputs['Color'], grain_mix.inputs['A'])
    links.new(grain_ramp.outputs['Color'], grain_mix.inputs['B'])
    links.new(setts.outputs['Fac'], joint_mask.inputs['Value'])
    links.new(joint_mask.outputs['Result'], joint_mix.inputs['Factor'])
    links.new(grain_mix.outputs['Result'], joint_mix.inputs['A'])
    links.new(joint_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(joint_mask.outputs['Result'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(crown.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    wobble.inputs['Scale'].default_value = 9.0
    wobble.inputs['Detail'].default_value = 3.0
    warp.inputs['Factor'].default_value = 0.05
    setts.inputs['Scale'].default_value = 1.0
    setts.inputs['Brick Width'].default_value = 0.12
    setts.inputs['Row Height'].default_value = 0.1
    setts.inputs['Mortar Size'].default_value = 0.02
    setts.inputs['Mortar Smooth'].default_value = 1.0
    setts.inputs['Bias'].default_value = 0.0
    setts.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    setts.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    setts.inputs['Mortar'].default_value = [0.5, 0.5, 0.5, 1.0]
    crown.inputs['Value'].default_value = 1.0
    stone_ramp.color_ramp.elements[0].position = 0.0
    stone_ramp.color_ramp.elements[0].color = [0.05, 0.05, 0.055, 1.0]
    stone_ramp.color_ramp.elements[1].position = 1.0
    stone_ramp.color_ramp.elements[1].color = [0.17, 0.16, 0.15, 1.0]
    stop = stone_ramp.color_ramp.elements.new(0.5)
    stop.color = [0.1, 0.095, 0.095, 1.0]
    grain.inputs['Scale'].default_value = 180.0
    grain_ramp.color_ramp.elements[0].position = 0.0
    grain_ramp.color_ramp.elements[0].color = [0.55, 0.55, 0.55, 1.0]
    grain_ramp.color_ramp.elements[1].position = 1.0
    grain_ramp.color_ramp.elements[1].color = [1.0, 1.0, 1.0, 1.0]
    grain_mix.inputs['Factor'].default_value = 1.0
    joint_mask.inputs['From Min'].default_value = 0.55
    joint_mask.inputs['From Max'].default_value = 0.85
    joint_mix.inputs['B'].default_value = [0.03, 0.025, 0.02, 1.0]
    rough.inputs['To Min'].default_value = 0.55
    rough.inputs['To Max'].default_value = 0.95
    bsdf.inputs['Specular IOR Level'].default_value = 0.45
    bump.inputs['Strength'].default_value = 1.0
    bump.inputs['Distance'].default_value = 0.02

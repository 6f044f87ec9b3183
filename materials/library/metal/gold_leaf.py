# matfarm: dialect=named blender=5.0
# family: metal
# name: Gold Leaf
# tags: metal, gold, gold leaf, gilded, squares, wrinkled, shiny, yellow, decorative
import bpy


def shader_material(material: bpy.types.Material):
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    output = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    coords = nodes.new('ShaderNodeTexCoord')
    sheets = nodes.new('ShaderNodeTexBrick')
    sheet_ramp = nodes.new('ShaderNodeValToRGB')
    crinkle = nodes.new('ShaderNodeTexVoronoi')
    crinkle_tone = nodes.new('ShaderNodeMapRange')
    tone_mix = nodes.new('ShaderNodeMix')
    seam = nodes.new('ShaderNodeMapRange')
    seam_mix = nodes.new('ShaderNodeMix')
    rough = nodes.new('ShaderNodeMapRange')
    height = nodes.new('ShaderNodeMath')
    bump = nodes.new('ShaderNodeBump')

    sheets.offset = 0.35
    sheets.offset_frequency = 1
    crinkle.feature = 'DISTANCE_TO_EDGE'
    tone_mix.data_type = 'RGBA'
    tone_mix.blend_type = 'MULTIPLY'
    seam_mix.data_type = 'RGBA'
    seam_mix.blend_type = 'MULTIPLY'
    height.operation = 'MULTIPLY_ADD'

    links.new(coords.outputs['Object'], sheets.inputs['Vector'])
    links.new(coords.outputs['Object'], crinkle.inputs['Vector'])
    links.new(sheets.outputs['Color'], sheet_ramp.inputs['Fac'])
    links.new(crinkle.outputs['Distance'], crinkle_tone.inputs['Value'])
    links.new(sheet_ramp.outputs['Color'], tone_mix.inputs['A'])
    links.new(crinkle_tone.outputs['Result'], tone_mix.inputs['B'])
    links.new(sheets.outputs['Fac'], seam.inputs['Value'])
    links.new(tone_mix.outputs['Result'], seam_mix.inputs['A'])
    links.new(seam.outputs['Result'], seam_mix.inputs['B'])
    links.new(seam_mix.outputs['Result'], bsdf.inputs['Base Color'])
    links.new(crinkle.outputs['Distance'], rough.inputs['Value'])
    links.new(rough.outputs['Result'], bsdf.inputs['Roughness'])
    links.new(sheets.outputs['Fac'], height.inputs['Value'])
    links.new(crinkle.outputs['Distance'], height.inputs['Value_002'])
    links.new(height.outputs['Value'], bump.inputs['Height'])
    links.new(bump.outputs['Normal'], bsdf.inputs['Normal'])
    links.new(bsdf.outputs['BSDF'], output.inputs['Surface'])

    sheets.inputs['Scale'].default_value = 1.0
    sheets.inputs['Brick Width'].default_value = 0.08
    sheets.inputs['Row Height'].default_value = 0.08
    sheets.inputs['Mortar Size'].default_value = 0.001
    sheets.inputs['Mortar Smooth'].default_value = 0.5
    sheets.inputs['Color1'].default_value = [1.0, 1.0, 1.0, 1.0]
    sheets.inputs['Color2'].default_value = [0.0, 0.0, 0.0, 1.0]
    sheets.inputs['Mortar'].default_value = [0.0, 0.0, 0.0, 1.0]
    sheet_ramp.color_ramp.elements[0].position = 0.0
    sheet_ramp.color_ramp.elements[0].color = [0.85, 0.45, 0.08, 1.0]
    sheet_ramp.color_ramp.elements[1].position = 1.0
    sheet_ramp.color_ramp.elements[1].color = [1.0, 0.6, 0.18, 1.0]
    crinkle.inputs['Scale'].default_value = 60.0
    crinkle_tone.inputs['From Min'].default_value = 0.0
    crinkle_tone.inputs['From Max'].default_value = 0.15
    crinkle_tone.inputs['To Min'].default_value = 0.7
    crinkle_tone.inputs['To Max'].default_value = 1.0
    tone_mix.inputs['Factor'].default_value = 1.0
    seam.inputs['From Min'].default_value = 0.0
    seam.inputs['From Max'].default_value = 1.0
    seam.inputs['To Min'].default_value = 1.0
    seam.inputs['To Max'].default_value = 0.8
    seam_mix.inputs['Factor'].default_value = 1.0
    rough.inputs['From Max'].default_value = 0.3
    rough.inputs['To Min'].default_value = 0.3
    rough.inputs['To Max'].default_value = 0.15
    height.inputs['Value_001'].default_value = 0.15
    bsdf.inputs['Metallic'].default_value = 1.0
    bump.inputs['Strength'].default_value = 0.4
    bump.inputs['Distance'].default_value = 0.002

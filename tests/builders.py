# SPDX-License-Identifier: GPL-3.0-or-later
"""Small program builders for tests."""

HEADER = '''import bpy

def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
'''


def program(*lines: str, header: str = "") -> str:
    """A material program whose body is ``lines`` (each indented into the function)."""
    body = "".join(f"    {line}\n" for line in lines)
    return header + HEADER + body


def noise_program(scale: float = 5.0) -> str:
    """A valid textured material in the 3.3 dialect (index-based)."""
    return program(
        "out = nodes.new('ShaderNodeOutputMaterial')",
        "bsdf = nodes.new('ShaderNodeBsdfPrincipled')",
        "noise = nodes.new('ShaderNodeTexNoise')",
        "ramp = nodes.new('ShaderNodeValToRGB')",
        "links.new(bsdf.outputs[0], out.inputs[0])",
        "links.new(noise.outputs[0], ramp.inputs[0])",
        "links.new(ramp.outputs[0], bsdf.inputs[0])",
        f"noise.inputs[2].default_value = {scale}",
        "noise.inputs[3].default_value = 8.0",
        "ramp.color_ramp.elements[0].color = [0.05, 0.02, 0.01, 1.0]",
        "ramp.color_ramp.elements[1].color = [0.9, 0.7, 0.4, 1.0]",
    )


def uniform_program(color=(0.5, 0.3, 0.2, 1.0)) -> str:
    """A flat diffuse colour: no structure, so it must be degenerate."""
    return program(
        "out = nodes.new('ShaderNodeOutputMaterial')",
        "bsdf = nodes.new('ShaderNodeBsdfDiffuse')",
        "links.new(bsdf.outputs[0], out.inputs[0])",
        f"bsdf.inputs[0].default_value = {list(color)}",
    )


def flat_principled_program(color=(0.05, 0.15, 0.6, 1.0), roughness=0.2) -> str:
    """A flat Principled BSDF colour (3.3 indices): no texture, so it must be degenerate."""
    return program(
        "out = nodes.new('ShaderNodeOutputMaterial')",
        "bsdf = nodes.new('ShaderNodeBsdfPrincipled')",
        "links.new(bsdf.outputs[0], out.inputs[0])",
        f"bsdf.inputs[0].default_value = {list(color)}",
        f"bsdf.inputs[9].default_value = {roughness}",
    )


TIMINGS = {"timings", "exec_s", "render_s", "workers", "input", "render_used_s"}
"""result.json fields that legitimately differ between equal runs."""


def strip_timings(value):
    """``value`` (a result.json as JSON) without :data:`TIMINGS` fields, recursively."""
    if isinstance(value, dict):
        return {k: strip_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [strip_timings(v) for v in value]
    return value

# SPDX-License-Identifier: GPL-3.0-or-later
"""Blender 3.3 shims, each from a 3.3-era snippet, checked on the real bpy node tree.

These run bpy inside the test process (one BlenderWorker), so the resulting nodes can be
inspected directly.
"""

from __future__ import annotations

import pytest

from matfarm.materials.sandbox import PolicyViolation, ProgramRuntimeError
from matfarm.workers.execute import detect_dialect, execute_program
from tests.builders import program
from tests.conftest import FAST

pytestmark = pytest.mark.blender


@pytest.fixture(scope="module")
def worker(tmp_path_factory):
    from matfarm.workers.worker import BlenderWorker

    return BlenderWorker(FAST, tmp_path_factory.mktemp("inproc"))


@pytest.fixture
def build(worker):
    def _build(*lines, dialect="3.3"):
        material = worker._new_material()
        outcome = execute_program(material, program(*lines), dialect)
        return material.node_tree, outcome

    yield _build
    worker.cleanup()
    assert worker.leftovers() == 0


def node(tree, idname, n=0):
    return [x for x in tree.nodes if x.bl_idname == idname][n]


def inp(n, ident):
    return next(s for s in n.inputs if s.identifier == ident)


def approx(a, b, tol=1e-5):
    if isinstance(a, (list, tuple)) or hasattr(a, "__len__"):
        return all(abs(x - y) < tol for x, y in zip(a, b, strict=True))
    return abs(a - b) < tol


def test_principled_indices_and_33_defaults(build):
    tree, out = build(
        "o = nodes.new('ShaderNodeOutputMaterial')",
        "b = nodes.new('ShaderNodeBsdfPrincipled')",
        "bump = nodes.new('ShaderNodeBump')",
        "links.new(b.outputs[0], o.inputs[0])",
        "links.new(bump.outputs[0], b.inputs[22])",
        "b.inputs[9].default_value = 0.31",
        "b.inputs[7].default_value = 0.7",
        "b.inputs[6].default_value = 0.2",
        "b.inputs[19].default_value = [1.0, 0.0, 0.0, 1.0]",
        "b.inputs[17].default_value = 0.4",
    )
    b = node(tree, "ShaderNodeBsdfPrincipled")
    assert approx(inp(b, "Roughness").default_value, 0.31)
    assert approx(inp(b, "Specular IOR Level").default_value, 0.7)
    assert approx(inp(b, "Metallic").default_value, 0.2)
    assert approx(inp(b, "Transmission Weight").default_value, 0.4)
    assert inp(b, "Normal").is_linked and not inp(b, "Coat Tint").is_linked
    assert approx(inp(b, "Emission Color").default_value, [1, 0, 0, 1])
    assert approx(inp(b, "Emission Strength").default_value, 1.0)  # 3.3 default
    assert approx(inp(b, "IOR").default_value, 1.45)
    assert b.distribution == "GGX" and b.subsurface_method == "RANDOM_WALK_SKIN"
    assert any("inputs[9] -> 'Roughness'" in n for n in out.notes)


def test_principled_versioning_conversions(build):
    tree, _ = build(
        "b = nodes.new('ShaderNodeBsdfPrincipled')",
        "b.inputs[0].default_value = [0.8, 0.2, 0.2, 1.0]",
        "b.inputs[1].default_value = 0.5",
        "b.inputs[3].default_value = [0.2, 0.8, 0.2, 1.0]",
        "b.inputs[12].default_value = 0.5",
        "b.inputs[14].default_value = 1.0",
        "b.inputs[8].default_value = 0.5",
        "b.subsurface_method = 'RANDOM_WALK_FIXED_RADIUS'",
    )
    b = node(tree, "ShaderNodeBsdfPrincipled")
    assert approx(inp(b, "Base Color").default_value, [0.5, 0.5, 0.2, 1.0])
    assert approx(inp(b, "Subsurface Weight").default_value, 1.0)
    assert approx(inp(b, "Subsurface Scale").default_value, 0.5)
    assert approx(inp(b, "Sheen Weight").default_value, 0.1)
    assert approx(inp(b, "Coat Weight").default_value, 0.25)
    tint = inp(b, "Specular Tint").default_value
    assert approx(tint, [0.75, 0.75, 0.6, 1.0])  # mix(white, base, 0.5), metallic 0
    assert b.subsurface_method == "RANDOM_WALK"


def test_linked_subsurface_inserts_mix_node(build):
    tree, _ = build(
        "b = nodes.new('ShaderNodeBsdfPrincipled')",
        "n = nodes.new('ShaderNodeTexNoise')",
        "links.new(n.outputs[0], b.inputs[1])",
    )
    b = node(tree, "ShaderNodeBsdfPrincipled")
    mix = node(tree, "ShaderNodeMix")
    assert mix.data_type == "RGBA"
    assert inp(b, "Base Color").links[0].from_node == mix
    assert inp(b, "Subsurface Scale").links[0].from_node.bl_idname == "ShaderNodeTexNoise"


def test_transmission_roughness_is_dropped_with_a_note(build):
    tree, out = build(
        "b = nodes.new('ShaderNodeBsdfPrincipled')",
        "n = nodes.new('ShaderNodeTexNoise')",
        "links.new(n.outputs[0], b.inputs[18])",
        "b.inputs[18].default_value = 0.3",
    )
    assert len(tree.links) == 0
    assert any("Transmission Roughness" in n for n in out.notes)


@pytest.mark.parametrize("kind", ["FBM", "MULTIFRACTAL", "RIDGED_MULTIFRACTAL",
                                  "HYBRID_MULTIFRACTAL", "HETERO_TERRAIN"])
def test_musgrave_becomes_noise(build, kind):
    tree, out = build(
        "m = nodes.new('ShaderNodeTexMusgrave')",
        "e = nodes.new('ShaderNodeEmission')",
        "links.new(m.outputs[0], e.inputs[1])",
        f"m.musgrave_type = '{kind}'",
        "m.musgrave_dimensions = '4D'",
        "m.inputs[3].default_value = 4.0",
        "m.inputs[4].default_value = 1.5",
        "m.inputs[5].default_value = 3.0",
        "m.inputs[6].default_value = 0.3",
    )
    n = node(tree, "ShaderNodeTexNoise")
    assert n.noise_type == kind and n.noise_dimensions == "4D" and not n.normalize
    assert approx(inp(n, "Roughness").default_value, 3.0 ** -1.5)
    assert approx(inp(n, "Lacunarity").default_value, 3.0)
    assert approx(inp(n, "Detail").default_value, 3.0)
    assert approx(inp(n, "Offset").default_value, 0.3)
    assert any("Musgrave" in x for x in out.notes)


def test_musgrave_low_detail_scales_the_output(build):
    tree, _ = build(
        "m = nodes.new('ShaderNodeTexMusgrave')",
        "e = nodes.new('ShaderNodeEmission')",
        "links.new(m.outputs[0], e.inputs[1])",
        "m.musgrave_type = 'MULTIFRACTAL'",
        "m.inputs[3].default_value = 0.5",
    )
    n = node(tree, "ShaderNodeTexNoise")
    assert approx(inp(n, "Detail").default_value, 0.0)
    e = node(tree, "ShaderNodeEmission")
    add = inp(e, "Strength").links[0].from_node
    assert add.bl_idname == "ShaderNodeMath" and add.operation == "ADD"
    assert approx(add.inputs[1].default_value, 0.5)
    mul = add.inputs[0].links[0].from_node
    assert mul.operation == "MULTIPLY" and mul.inputs[0].links[0].from_node == n


def test_musgrave_linked_dimension_builds_math(build):
    tree, _ = build(
        "m = nodes.new('ShaderNodeTexMusgrave')",
        "v = nodes.new('ShaderNodeValue')",
        "links.new(v.outputs[0], m.inputs[4])",
    )
    n = node(tree, "ShaderNodeTexNoise")
    pw = inp(n, "Roughness").links[0].from_node
    assert pw.operation == "POWER" and approx(pw.inputs[0].default_value, 2.0)


def test_velvet_becomes_sheen(build):
    tree, out = build("v = nodes.new('ShaderNodeBsdfVelvet')", "v.inputs[1].default_value = 0.7")
    s = node(tree, "ShaderNodeBsdfSheen")
    assert s.distribution == "ASHIKHMIN" and approx(inp(s, "Roughness").default_value, 0.7)


def test_combine_and_separate_rgb_hsv(build):
    tree, _ = build(
        "c = nodes.new('ShaderNodeCombineHSV')",
        "s = nodes.new('ShaderNodeSeparateRGB')",
        "x = nodes.new('ShaderNodeCombineRGB')",
        "links.new(s.outputs[1], c.inputs[2])",
        "links.new(x.outputs[0], s.inputs[0])",
        "c.inputs[0].default_value = 0.3",
        "x.inputs[2].default_value = 0.9",
    )
    c = node(tree, "ShaderNodeCombineColor", 0)
    x = node(tree, "ShaderNodeCombineColor", 1)
    s = node(tree, "ShaderNodeSeparateColor")
    assert c.mode == "HSV" and x.mode == "RGB" and s.mode == "RGB"
    assert approx(inp(c, "Red").default_value, 0.3)
    assert approx(inp(x, "Blue").default_value, 0.9)
    assert inp(c, "Blue").links[0].from_socket.identifier == "Green"


def test_bump_noise_voronoi_index_shifts(build):
    tree, _ = build(
        "b = nodes.new('ShaderNodeBump')",
        "n = nodes.new('ShaderNodeTexNoise')",
        "v = nodes.new('ShaderNodeTexVoronoi')",
        "links.new(n.outputs[0], b.inputs[2])",
        "n.inputs[5].default_value = 2.5",
        "v.feature = 'SMOOTH_F1'",
        "v.distance = 'MINKOWSKI'",
        "v.inputs[3].default_value = 0.7",
        "v.inputs[4].default_value = 1.5",
        "v.inputs[5].default_value = 0.4",
    )
    b = node(tree, "ShaderNodeBump")
    assert inp(b, "Height").is_linked
    assert approx(inp(b, "Distance").default_value, 1.0)
    assert approx(inp(b, "Filter Width").default_value, 1.0)
    n = node(tree, "ShaderNodeTexNoise")
    assert approx(inp(n, "Distortion").default_value, 2.5)
    v = node(tree, "ShaderNodeTexVoronoi")
    assert approx(inp(v, "Smoothness").default_value, 0.7)
    assert approx(inp(v, "Exponent").default_value, 1.5)
    assert approx(inp(v, "Randomness").default_value, 0.4)


def test_noise_roughness_is_clamped_like_3x(build):
    tree, _ = build("n = nodes.new('ShaderNodeTexNoise')", "n.inputs[4].default_value = 1.7")
    assert approx(inp(node(tree, "ShaderNodeTexNoise"), "Roughness").default_value, 1.0)


def test_sharp_glossy_becomes_ggx_with_zero_roughness(build):
    tree, _ = build(
        "g = nodes.new('ShaderNodeBsdfGlossy')",
        "n = nodes.new('ShaderNodeTexNoise')",
        "links.new(n.outputs[0], g.inputs[1])",
        "g.distribution = 'SHARP'",
        "links.new(n.outputs[1], g.inputs[2])",
    )
    g = node(tree, "ShaderNodeBsdfAnisotropic")
    assert g.distribution == "GGX"
    assert not inp(g, "Roughness").is_linked and approx(inp(g, "Roughness").default_value, 0)
    assert inp(g, "Normal").is_linked  # 3.3 index 2 of Glossy is Normal


def test_changed_defaults_are_materialised(build):
    tree, _ = build(
        "a = nodes.new('ShaderNodeBsdfAnisotropic')",
        "d = nodes.new('ShaderNodeDisplacement')",
        "k = nodes.new('ShaderNodeBlackbody')",
        "f = nodes.new('ShaderNodeFresnel')",
        "s = nodes.new('ShaderNodeSubsurfaceScattering')",
    )
    assert approx(inp(node(tree, "ShaderNodeBsdfAnisotropic"), "Anisotropy").default_value, 0.5)
    assert node(tree, "ShaderNodeBsdfAnisotropic").distribution == "GGX"
    assert approx(inp(node(tree, "ShaderNodeDisplacement"), "Scale").default_value, 1.0)
    assert approx(inp(node(tree, "ShaderNodeBlackbody"), "Temperature").default_value, 1500.0)
    assert approx(inp(node(tree, "ShaderNodeFresnel"), "IOR").default_value, 1.45)
    sss = node(tree, "ShaderNodeSubsurfaceScattering")
    assert approx(inp(sss, "Scale").default_value, 1.0) and sss.falloff == "RANDOM_WALK_SKIN"


def test_light_path_output_index_shift(build):
    tree, _ = build(
        "lp = nodes.new('ShaderNodeLightPath')",
        "e = nodes.new('ShaderNodeEmission')",
        "links.new(lp.outputs[7], e.inputs[1])",
    )
    assert tree.links[0].from_socket.identifier == "Ray Length"


def test_names_work_in_both_dialects(build):
    tree, _ = build(
        "b = nodes.new('ShaderNodeBsdfPrincipled')",
        "b.inputs['Roughness'].default_value = 0.2",
        "b.inputs['Coat Weight'].default_value = 0.3",
        "b.inputs['Specular'].default_value = 0.9",
    )
    b = node(tree, "ShaderNodeBsdfPrincipled")
    assert approx(inp(b, "Roughness").default_value, 0.2)
    assert approx(inp(b, "Coat Weight").default_value, 0.3)
    assert approx(inp(b, "Specular IOR Level").default_value, 0.9)


def test_current_dialect_passes_indices_through(build):
    tree, out = build("b = nodes.new('ShaderNodeBsdfPrincipled')",
                      "b.inputs[2].default_value = 0.2", dialect="5.0")
    b = node(tree, "ShaderNodeBsdfPrincipled")
    assert approx(inp(b, "Roughness").default_value, 0.2)
    assert approx(inp(b, "IOR").default_value, 1.5) and out.notes == ()


def test_removed_type_in_current_dialect_is_runtime_error(build):
    with pytest.raises(ProgramRuntimeError, match="ShaderNodeTexMusgrave"):
        build("m = nodes.new('ShaderNodeTexMusgrave')", dialect="5.0")


def test_denied_node_types(build):
    for t in ("ShaderNodeScript", "ShaderNodeTexImage", "ShaderNodeTexIES"):
        with pytest.raises(PolicyViolation, match=t):
            build(f"x = nodes.new('{t}')")


def test_ramps_curves_and_arrays(build):
    tree, _ = build(
        "r = nodes.new('ShaderNodeValToRGB')",
        "r.color_ramp.interpolation = 'CONSTANT'",
        "r.color_ramp.elements.new(0.5)",
        "r.color_ramp.elements[1].color = [1.0, 0.0, 0.0, 1.0]",
        "c = nodes.new('ShaderNodeRGBCurve')",
        "c.mapping.curves[3].points.new(0.5, 0.8)",
        "c.mapping.curves[3].points[0].location = [0.0, 0.1]",
        "m = nodes.new('ShaderNodeMapping')",
        "m.inputs[3].default_value[0] = 4.0",
        "x = m.inputs[3].default_value[0] * 2",
    )
    r = node(tree, "ShaderNodeValToRGB").color_ramp
    assert r.interpolation == "CONSTANT" and len(r.elements) == 3
    assert approx(r.elements[1].color, [1, 0, 0, 1])
    pts = node(tree, "ShaderNodeRGBCurve").mapping.curves[3].points
    assert len(pts) == 3 and approx(pts[0].location, [0.0, 0.1])
    assert approx(inp(node(tree, "ShaderNodeMapping"), "Scale").default_value, [4, 1, 1])


def test_header_selects_dialect():
    assert detect_dialect("# matfarm: dialect=named blender=5.0.1\nimport bpy\n") == "5.0"
    assert detect_dialect("import bpy\n") == "3.3"
    assert detect_dialect("# matfarm: blender=3.3\n") == "3.3"
    assert detect_dialect("import bpy\n", "5.0") == "5.0"

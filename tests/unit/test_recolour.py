# SPDX-License-Identifier: GPL-3.0-or-later
"""Which colours reach a material's surface colour, and how a palette shift moves them
(hand-built graphs, no Blender; ``tests/integration/test_colour_fit.py`` renders)."""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

from matfarm.jobs.colour_fit import Stats, _Fit, colour_stats, fit_error, lab_distance
from matfarm.materials.graph import GraphLink, GraphNode, MaterialGraph, Ramp, RampStop
from matfarm.materials.mutate import AUG, mutate
from matfarm.materials.params import parameter_space
from matfarm.materials.recolour import (
    PaletteShift,
    colour_params,
    lab_to_linear,
    linear_to_lab,
    recolour,
)


def _ramp(name: str, *colours: list[float]) -> GraphNode:
    stops = [RampStop(i / max(len(colours) - 1, 1), c) for i, c in enumerate(colours)]
    return GraphNode(name=name, type="ShaderNodeValToRGB",
                     ramp=Ramp(color_mode="RGB", interpolation="LINEAR",
                               hue_interpolation="NEAR", stops=stops))


def _graph() -> MaterialGraph:
    """Principled: Base Color <- Mix(A <- ramp, B unlinked) <- Noise; Roughness <- a second
    ramp; an unlinked emission colour; a ramp that feeds nothing live."""
    nodes = [
        GraphNode(name="Material Output", type="ShaderNodeOutputMaterial",
                  attrs={"target": "ALL", "is_active_output": True}),
        GraphNode(name="Principled BSDF", type="ShaderNodeBsdfPrincipled",
                  inputs={"Roughness": 0.5, "Emission Color": [1.0, 0.5, 0.0, 1.0]}),
        GraphNode(name="Mix", type="ShaderNodeMix",
                  inputs={"Factor_Float": 0.5, "B_Color": [0.2, 0.4, 0.6, 1.0]},
                  attrs={"data_type": "RGBA", "blend_type": "MIX"}),
        _ramp("Color Ramp", [0.1, 0.05, 0.02, 1.0], [0.8, 0.6, 0.3, 1.0]),
        _ramp("Color Ramp.001", [0.3, 0.3, 0.3, 1.0], [0.9, 0.9, 0.9, 1.0]),
        _ramp("Color Ramp.002", [0.0, 1.0, 0.0, 1.0], [1.0, 0.0, 1.0, 1.0]),
        GraphNode(name="Noise Texture", type="ShaderNodeTexNoise", inputs={"Scale": 5.0}),
    ]
    links = [
        GraphLink("Principled BSDF", "BSDF", "Material Output", "Surface"),
        GraphLink("Mix", "Result_Color", "Principled BSDF", "Base Color"),
        GraphLink("Color Ramp", "Color", "Mix", "A_Color"),
        GraphLink("Noise Texture", "Fac", "Color Ramp", "Fac"),
        GraphLink("Noise Texture", "Fac", "Mix", "Factor_Float"),
        GraphLink("Color Ramp.001", "Color", "Principled BSDF", "Roughness"),
        GraphLink("Noise Texture", "Fac", "Color Ramp.001", "Fac"),
    ]
    return MaterialGraph(nodes=nodes, links=links, blender="5.0.1")


def _flat(rgb: list[float]) -> MaterialGraph:
    return MaterialGraph(nodes=[
        GraphNode(name="Material Output", type="ShaderNodeOutputMaterial",
                  attrs={"target": "ALL", "is_active_output": True}),
        GraphNode(name="Diffuse BSDF", type="ShaderNodeBsdfDiffuse",
                  inputs={"Color": [*rgb, 1.0], "Roughness": 0.0})],
        links=[GraphLink("Diffuse BSDF", "BSDF", "Material Output", "Surface")],
        blender="5.0.1")


def test_colour_params_follow_colour_sockets_into_the_surface_colour():
    ids = [p.id for p in colour_params(_graph())]
    assert sorted(ids) == ["Color Ramp:ramp/stops/0/color", "Color Ramp:ramp/stops/1/color",
                           "Mix:inputs/B_Color"]
    # the roughness ramp, the emission colour and the ramp feeding nothing are left alone
    assert [p.id for p in colour_params(_flat([0.5, 0.2, 0.1]))] == [
        "Diffuse BSDF:inputs/Color"]


def test_lab_round_trip_and_known_values():
    rgb = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 1.0], [0.2, 0.5, 0.8], [0.9, 0.1, 0.05]])
    assert np.allclose(lab_to_linear(linear_to_lab(rgb)), rgb, atol=1e-9)
    assert np.allclose(linear_to_lab(rgb[1]), [100.0, 0.0, 0.0], atol=1e-3)
    assert linear_to_lab(np.array([0.18, 0.18, 0.18]))[0] == pytest.approx(49.5, abs=0.2)


def test_zero_shift_keeps_the_graph_and_gains_move_channels():
    g = _graph()
    params = colour_params(g)
    assert recolour(g, params, PaletteShift()) == g
    warmer = recolour(g, params, PaletteShift((np.log(2.0), 0.0, -np.log(2.0)), 0.0))
    before = {p.id: p.value for p in parameter_space(g)}
    after = {p.id: p.value for p in parameter_space(warmer)}
    for p in params:
        r, gg, b = before[p.id][:3]
        assert after[p.id][0] == pytest.approx(min((r + 0.01) * 2 - 0.01, 1.0))
        assert after[p.id][1] == pytest.approx(gg)
        assert after[p.id][2] == pytest.approx((b + 0.01) / 2 - 0.01)
        assert after[p.id][3] == before[p.id][3]  # alpha kept
    changed = {k for k in before if before[k] != after[k]}
    assert changed == {p.id for p in params}  # nothing else moved


def test_contrast_spreads_lightness_about_the_palette_mean():
    g = _flat([0.5, 0.5, 0.5])
    two = MaterialGraph(nodes=[*g.nodes[:1], GraphNode(
        name="Diffuse BSDF", type="ShaderNodeBsdfDiffuse", inputs={"Roughness": 0.0}),
        _ramp("Color Ramp", [0.1, 0.1, 0.1, 1.0], [0.5, 0.5, 0.5, 1.0])],
        links=[*g.links, GraphLink("Color Ramp", "Color", "Diffuse BSDF", "Color")],
        blender="5.0.1")
    params = colour_params(two)
    moved = recolour(two, params, PaletteShift((0.0, 0.0, 0.0), np.log(1.5)))
    ls_before = linear_to_lab(np.array([p.value[:3] for p in params]))[:, 0]
    ls_after = linear_to_lab(np.array([p.value[:3] for p in colour_params(moved)]))[:, 0]
    assert ls_after.mean() == pytest.approx(ls_before.mean(), abs=1e-6)
    assert np.ptp(ls_after) == pytest.approx(1.5 * np.ptp(ls_before), rel=1e-6)


def test_variants_keep_fitted_colours():
    g = _graph()
    keep = tuple(p.id for p in colour_params(g))
    for i in range(20):
        m = mutate(g, np.random.default_rng([0, i]), AUG, keep=keep)
        assert not set(m.changed) & set(keep)
    moved = [mutate(g, np.random.default_rng([0, i]), AUG).changed for i in range(20)]
    assert any(set(c) & set(keep) for c in moved)  # without keep, augmentation recolours


def _jpeg(rgb: tuple[float, float, float], noise: float = 0.0, size: int = 256) -> bytes:
    rng = np.random.default_rng(0)
    pix = np.clip(np.array(rgb) + rng.normal(0, noise, (size, size, 3)), 0, 1)
    buf = io.BytesIO()
    Image.fromarray((pix * 255 + 0.5).astype("uint8")).save(buf, "JPEG", quality=95)
    return buf.getvalue()


def test_colour_stats_of_flat_images():
    grey = colour_stats(_jpeg((0.5, 0.5, 0.5)))
    assert grey.lab[0] == pytest.approx(53.4, abs=0.5) and abs(grey.lab[1]) < 1
    assert grey.spread < 0.5
    assert colour_stats(_jpeg((0.5, 0.5, 0.5), noise=0.1)).spread > grey.spread
    red = colour_stats(_jpeg((0.8, 0.2, 0.1)))
    assert red.lab[1] > 40 and lab_distance(red, grey) > 40
    assert fit_error(grey, grey) == 0.0


def test_secant_step_uses_the_measured_slope():
    target = Stats(linear=np.array([0.2, 0.2, 0.2]), lab=np.zeros(3), spread=4.0)
    fit = _Fit("x", _graph(), target)
    start = Stats(linear=np.array([0.4, 0.1, 0.2]), lab=np.zeros(3), spread=4.0)
    fit.tried.append((np.zeros(4), start))
    first = fit.next_shift()  # slope 1: the log ratio of target to render
    assert first[:3] == pytest.approx(np.log([0.2001 / 0.4001, 0.2001 / 0.1001, 1.0]))
    # the render moved only half as far as asked (slope 0.5): the next step doubles
    half = np.exp(np.log(start.linear + 1e-4) + 0.5 * first[:3]) - 1e-4
    fit.tried.append((first, Stats(linear=half, lab=np.zeros(3), spread=4.0)))
    second = fit.next_shift()
    assert fit.slope[:2] == pytest.approx([0.5, 0.5])
    assert second[:2] == pytest.approx(2 * first[:2])

# SPDX-License-Identifier: GPL-3.0-or-later
"""Parameter space and mutation, checked statistically on hand-built graphs (no Blender)."""

from __future__ import annotations

import colorsys

import numpy as np
import pytest

from matfarm.materials.graph import GraphLink, GraphNode, MaterialGraph, Ramp, RampStop
from matfarm.materials.mutate import AUG, MCMC, MutationError, mcmc_subset, mutate
from matfarm.materials.params import apply, parameter_space, same_value

DRAWS = 400


def _graph(noise_scale: float = 5.0) -> MaterialGraph:
    """Output <- Principled <- ColorRamp <- Noise, plus a Math node, in current terms."""
    nodes = [
        GraphNode(name="Material Output", type="ShaderNodeOutputMaterial",
                  inputs={"Displacement": [0.0, 0.0, 0.0], "Thickness": 0.0},
                  attrs={"target": "ALL", "is_active_output": True}),
        GraphNode(name="Principled BSDF", type="ShaderNodeBsdfPrincipled",
                  inputs={"Metallic": 0.0, "Roughness": 0.62, "IOR": 1.5, "Alpha": 1.0,
                          "Normal": [0.0, 0.0, 0.0], "Weight": 0.0,
                          "Coat Tint": [0.9, 0.3, 0.1, 1.0]},
                  attrs={"distribution": "GGX", "subsurface_method": "RANDOM_WALK"}),
        GraphNode(name="Color Ramp", type="ShaderNodeValToRGB", inputs={},
                  ramp=Ramp(color_mode="RGB", interpolation="LINEAR", hue_interpolation="NEAR",
                            stops=[RampStop(0.2, [0.1, 0.05, 0.02, 1.0]),
                                   RampStop(0.8, [0.7, 0.5, 0.3, 1.0])])),
        GraphNode(name="Noise Texture", type="ShaderNodeTexNoise",
                  inputs={"Vector": [0.0, 0.0, 0.0], "W": 0.0, "Scale": noise_scale,
                          "Detail": 2.0, "Roughness": 0.5, "Lacunarity": 2.0,
                          "Distortion": 0.0},
                  attrs={"noise_dimensions": "3D", "noise_type": "FBM", "normalize": True}),
        GraphNode(name="Math", type="ShaderNodeMath", inputs={"Value": 0.5, "Value_001": 3.0},
                  attrs={"operation": "MULTIPLY", "use_clamp": False}),
        GraphNode(name="Brick Texture", type="ShaderNodeTexBrick",
                  inputs={"Scale": 5.0, "Mortar Size": 0.02},
                  attrs={"offset_frequency": 2, "squash_frequency": 2, "offset": 0.5,
                         "squash": 1.0}),
    ]
    links = [
        GraphLink("Principled BSDF", "BSDF", "Material Output", "Surface"),
        GraphLink("Color Ramp", "Color", "Principled BSDF", "Base Color"),
        GraphLink("Noise Texture", "Fac", "Color Ramp", "Fac"),
        GraphLink("Math", "Value", "Principled BSDF", "Specular IOR Level"),
        GraphLink("Brick Texture", "Fac", "Math", "Value_002"),
    ]
    return MaterialGraph(nodes=nodes, links=links, blender="5.0.1")


def _space(graph: MaterialGraph) -> dict:
    return {p.id: p for p in parameter_space(graph)}


def test_parameter_space_lists_every_kind_with_ranges_from_the_table():
    space = _space(_graph())
    assert space["Noise Texture:inputs/Scale"].range == (-1000.0, 1000.0)  # declared
    assert space["Noise Texture:inputs/Detail"].range == (0.0, 15.0)
    assert space["Principled BSDF:inputs/Roughness"].range == (0.0, 1.0)  # RNA factor
    assert space["Principled BSDF:inputs/Coat Tint"].type == "color"
    assert space["Noise Texture:attrs/noise_type"].items[3] == "FBM"
    assert space["Brick Texture:attrs/offset_frequency"].type == "int"
    assert space["Brick Texture:attrs/offset_frequency"].range == (1, 99)
    assert space["Color Ramp:ramp/interpolation"].items
    assert space["Color Ramp:ramp/stops/1/color"].value == [0.7, 0.5, 0.3, 1.0]
    assert not space["Noise Texture:inputs/Vector"].mutable  # implicit input
    assert not space["Math:attrs/operation"].mutable  # never sampled, as in the paper
    assert not space["Principled BSDF:inputs/Weight"].mutable
    assert space["Principled BSDF:inputs/IOR"].at_default  # 1.5 in 5.0
    assert not space["Principled BSDF:inputs/Roughness"].at_default


def test_ranges_widen_to_hold_the_current_value():
    space = _space(_graph(noise_scale=2500.0))
    assert space["Noise Texture:inputs/Scale"].range == (-1000.0, 2500.0)


def test_apply_changes_only_the_named_values():
    g = _graph()
    out = apply(g, {"Noise Texture:inputs/Scale": 7.5, "Color Ramp:ramp/stops/0/position": 0.9})
    before, after = _space(g), _space(out)
    changed = [k for k in before if not same_value(before[k].value, after[k].value)]
    # the moved stop sorts after the other one: both stops' positions and colours swap
    assert "Noise Texture:inputs/Scale" in changed
    assert after["Noise Texture:inputs/Scale"].value == 7.5
    assert after["Color Ramp:ramp/stops/1/position"].value == pytest.approx(0.9)
    assert set(changed) <= {"Noise Texture:inputs/Scale"} | {
        f"Color Ramp:ramp/stops/{i}/{f}" for i in (0, 1) for f in ("position", "color")}
    with pytest.raises(KeyError):
        apply(g, {"Nope:inputs/X": 1.0})


def test_mutation_is_deterministic_for_a_generator_seed():
    g = _graph()
    a = mutate(g, np.random.default_rng(7), AUG)
    b = mutate(g, np.random.default_rng(7), AUG)
    c = mutate(g, np.random.default_rng(8), AUG)
    assert a.graph == b.graph and a.changed == b.changed
    assert a.graph != c.graph


def _many(mode, **kw):
    g = _graph()
    rng = np.random.default_rng(1234)
    return g, [mutate(g, rng, mode, **kw) for _ in range(DRAWS)]


def test_aug_numeric_steps_stay_within_25_percent_and_the_range():
    g, runs = _many(AUG)
    base = _space(g)
    rough = [_space(m.graph)["Principled BSDF:inputs/Roughness"].value for m in runs]
    assert max(rough) <= min(0.62 * 1.25, 1.0) + 1e-9
    assert min(rough) >= 0.62 * 0.75 - 1e-9
    moved = [r for r in rough if r != 0.62]
    assert len(moved) > 0.9 * DRAWS  # off-default values are always drawn
    assert np.std(moved) > 0.05  # spread over the interval, not stuck
    # a value at 0 still moves by up to the minimum amount (0.05), clipped to [0, 1]
    metallic = [_space(m.graph)["Principled BSDF:inputs/Metallic"].value for m in runs]
    assert 0.0 <= min(metallic) and max(metallic) <= 0.05 + 1e-9
    for m in runs:
        for pid, p in _space(m.graph).items():
            if p.range is not None and p.type in ("float", "int"):
                assert p.range[0] - 1e-9 <= p.value <= p.range[1] + 1e-9, pid
        offset = _space(m.graph)["Brick Texture:attrs/offset_frequency"].value
        assert isinstance(offset, int) and 1 <= offset <= 99
    assert base["Noise Texture:inputs/Vector"].value == [0.0, 0.0, 0.0]


def test_aug_draws_defaults_with_probability_02_and_others_always():
    g, runs = _many(AUG)
    at_default = [p.id for p in parameter_space(g) if p.mutable and p.at_default]
    off_default = [p.id for p in parameter_space(g) if p.mutable and not p.at_default]
    rate_def = np.mean([pid in m.drawn for m in runs for pid in at_default])
    rate_off = np.mean([pid in m.drawn for m in runs for pid in off_default])
    assert abs(rate_def - 0.2) < 0.03
    assert rate_off == 1.0


def test_aug_hue_is_uniform_and_saturation_value_move_by_half():
    g, runs = _many(AUG)
    r0, g0, b0 = 0.7, 0.5, 0.3
    _, s0, v0 = colorsys.rgb_to_hsv(r0, g0, b0)
    hues, dsv = [], []
    for m in runs:
        c = _space(m.graph)["Color Ramp:ramp/stops/1/color"].value
        h, s, v = colorsys.rgb_to_hsv(*c[:3])
        hues.append(h)
        dsv += [abs(s - s0), abs(v - v0)]
        assert c[3] == 1.0 and all(0.0 <= x <= 1.0 for x in c)
    counts, _ = np.histogram(hues, bins=10, range=(0, 1))
    expected = len(hues) / 10
    chi2 = float(((counts - expected) ** 2 / expected).sum())
    assert chi2 < 27.9  # chi-square, 9 dof, p = 0.001
    assert max(dsv) <= 0.5 + 1e-6 and max(dsv) > 0.3


def test_categorical_and_boolean_flip_rates():
    g, runs = _many(AUG)
    # an enum is redrawn with p 0.25 from its 5 items: it changes with p 0.25 * 4/5 = 0.2
    flips = np.mean([_space(m.graph)["Color Ramp:ramp/interpolation"].value != "LINEAR"
                     for m in runs if "Color Ramp:ramp/interpolation" in m.drawn])
    assert abs(flips - 0.2) < 0.1
    # distribution is off its default (GGX, not MULTI_GGX): always drawn, and changes with
    # probability 0.25 * (n-1)/n
    items = _space(g)["Principled BSDF:attrs/distribution"].items
    dist = np.mean([_space(m.graph)["Principled BSDF:attrs/distribution"].value != "GGX"
                    for m in runs])
    assert abs(dist - 0.25 * (len(items) - 1) / len(items)) < 0.06
    _, mc = _many(MCMC, only=["Principled BSDF:attrs/distribution"])
    dist = np.mean([_space(m.graph)["Principled BSDF:attrs/distribution"].value != "GGX"
                    for m in mc])
    assert abs(dist - 0.2 * (len(items) - 1) / len(items)) < 0.06


def test_mcmc_perturbs_about_ten_percent_per_step_within_20_percent():
    g = _graph()
    mutable = [p for p in parameter_space(g) if p.mutable]
    expected = max(int(0.1 * len(mutable) + 0.5), 2)
    rng = np.random.default_rng(5)
    counts = []
    seen = set()
    for _ in range(DRAWS):
        m = mutate(g, rng, MCMC)
        counts.append(len(m.drawn))
        seen.update(m.drawn)
        after = _space(m.graph)
        for pid in m.changed:
            p, q = _space(g)[pid], after[pid]
            if p.type == "float":
                w = max(abs(p.value) * 0.2, 0.05)
                assert abs(q.value - p.value) <= w + 1e-6, pid
            if p.type == "color":
                h0, s0, v0 = colorsys.rgb_to_hsv(*p.value[:3])
                h1, s1, v1 = colorsys.rgb_to_hsv(*q.value[:3])
                dh = min(abs(h1 - h0), 1 - abs(h1 - h0))
                if s0 > 0.05 and s1 > 0.05 and v1 > 0.05:
                    assert dh <= 0.2 + 1e-3, pid
                assert abs(v1 - v0) <= 0.2 + 1e-3, pid
                if v1 > 1e-3:  # black has no saturation to compare
                    assert abs(s1 - s0) <= 0.2 + 1e-3, pid
    assert set(counts) == {expected}
    # parameters at their defaults are eligible too: every mutable one gets picked eventually
    assert seen == {p.id for p in mutable}


def test_mcmc_subset_needs_two_parameters():
    g = MaterialGraph(nodes=[GraphNode(name="Material Output", type="ShaderNodeOutputMaterial",
                                       inputs={"Displacement": [0.0, 0.0, 0.0]})],
                      links=[], blender="5.0.1")
    with pytest.raises(MutationError):
        mcmc_subset(g, np.random.default_rng(0))


def test_token_budget_resets_parameters_until_the_program_fits():
    g = _graph()
    lengths = {}

    def fits(graph):
        off = sum(not p.at_default for p in parameter_space(graph) if p.default is not None)
        lengths.setdefault("first", off)
        return off <= 3

    m = mutate(g, np.random.default_rng(3), AUG, fits=fits)
    assert m.reset
    assert fits(m.graph)
    with pytest.raises(MutationError):
        mutate(g, np.random.default_rng(3), AUG, fits=lambda graph: False)


def test_at_end_moves_every_number_to_the_end_of_its_reach():
    from matfarm.materials.mutate import at_end

    g = _graph(noise_scale=5.0)
    space = _space(g)
    low, high = _space(at_end(g, "low")), _space(at_end(g, "high"))
    assert low["Noise Texture:inputs/Scale"].value == pytest.approx(5.0 - 1.25)
    assert high["Noise Texture:inputs/Scale"].value == pytest.approx(5.0 + 1.25)
    # min_amount where 25 % is smaller, and the range clips (Metallic is a factor in [0, 1])
    assert high["Noise Texture:inputs/Distortion"].value == pytest.approx(0.05)
    assert low["Noise Texture:inputs/Distortion"].value == pytest.approx(-0.05)
    assert high["Principled BSDF:inputs/Metallic"].value == pytest.approx(0.05)
    assert low["Principled BSDF:inputs/Metallic"].value == 0.0
    for pid, p in space.items():
        if p.type in ("color", "enum", "bool") or not p.mutable:
            assert low[pid].value == p.value and high[pid].value == p.value, pid
    with pytest.raises(ValueError):
        at_end(g, "middle")

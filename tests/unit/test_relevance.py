# SPDX-License-Identifier: GPL-3.0-or-later
"""Which parameters can change a render (``materials.relevance``) and the ``fast`` MCMC
proposals drawn from them, on hand-built graphs (no Blender)."""

from __future__ import annotations

import numpy as np
import pytest

from matfarm.materials import relevance
from matfarm.materials.graph import GraphLink, GraphNode, MaterialGraph
from matfarm.materials.mutate import MCMC, MCMC_FAST, mutable, mutate
from matfarm.materials.params import parameter_space

OUT = GraphNode(name="Material Output", type="ShaderNodeOutputMaterial",
                attrs={"target": "ALL", "is_active_output": True})


def _principled(**inputs) -> GraphNode:
    base = {"Base Color": [0.5, 0.4, 0.3, 1.0], "Roughness": 0.5, "Coat Weight": 0.0,
            "Coat Roughness": 0.03, "Coat Tint": [1.0, 1.0, 1.0, 1.0], "Sheen Weight": 0.0,
            "Sheen Tint": [1.0, 1.0, 1.0, 1.0], "Emission Strength": 0.0,
            "Emission Color": [1.0, 1.0, 1.0, 1.0], "Subsurface Weight": 0.0,
            "Subsurface Scale": 0.05, "Thin Film Thickness": 0.0, "Thin Film IOR": 1.33}
    return GraphNode(name="Principled BSDF", type="ShaderNodeBsdfPrincipled",
                     inputs=base | inputs,
                     attrs={"distribution": "MULTI_GGX", "subsurface_method": "RANDOM_WALK"})


def _link(a: str, out: str, b: str, into: str) -> GraphLink:
    return GraphLink(from_node=a, from_socket=out, to_node=b, to_socket=into)


def _ids(graph: MaterialGraph) -> set[str]:
    return {p.id for p in relevance.relevant(graph)}


def _with_mix(data_type: str = "FLOAT", factor: float = 0.5) -> MaterialGraph:
    mix = GraphNode(name="Mix", type="ShaderNodeMix",
                    inputs={"Factor_Float": factor, "A_Float": 0.2, "B_Float": 0.8,
                            "A_Color": [0.1, 0.2, 0.3, 1.0], "B_Color": [0.7, 0.6, 0.5, 1.0],
                            "A_Vector": [0.0, 0.0, 0.0], "B_Vector": [1.0, 1.0, 1.0]},
                    attrs={"data_type": data_type, "factor_mode": "UNIFORM",
                           "blend_type": "MIX", "clamp_factor": True})
    into = "Roughness" if data_type == "FLOAT" else "Base Color"
    socket = "Result_Float" if data_type == "FLOAT" else "Result_Color"
    return MaterialGraph(nodes=[OUT, _principled(), mix], links=[
        _link("Principled BSDF", "BSDF", "Material Output", "Surface"),
        _link("Mix", socket, "Principled BSDF", into)], blender="5.0.1")


def test_a_mix_node_reads_only_the_sockets_of_its_data_type():
    floats, colours = _ids(_with_mix("FLOAT")), _ids(_with_mix("RGBA"))
    assert {"Mix:inputs/A_Float", "Mix:inputs/B_Float"} <= floats
    assert not {"Mix:inputs/A_Color", "Mix:inputs/B_Color", "Mix:inputs/A_Vector"} & floats
    assert {"Mix:inputs/A_Color", "Mix:inputs/B_Color"} <= colours
    assert not {"Mix:inputs/A_Float", "Mix:inputs/B_Float"} & colours
    # every one of them is a mutable parameter of the paper's space
    paper = {p.id for p in mutable(_with_mix("FLOAT"))}
    assert "Mix:inputs/A_Color" in paper


def test_a_mix_at_factor_zero_or_one_drops_the_side_it_does_not_show():
    assert "Mix:inputs/B_Float" not in _ids(_with_mix(factor=0.0))
    assert "Mix:inputs/A_Float" in _ids(_with_mix(factor=0.0))
    assert "Mix:inputs/A_Float" not in _ids(_with_mix(factor=1.0))
    assert {"Mix:inputs/A_Float", "Mix:inputs/B_Float"} <= _ids(_with_mix(factor=0.999))


def _shader_mix(fac: float) -> MaterialGraph:
    noise = GraphNode(name="Noise Texture", type="ShaderNodeTexNoise",
                      inputs={"Scale": 5.0, "Detail": 2.0, "Roughness": 0.5},
                      attrs={"noise_dimensions": "3D", "noise_type": "FBM",
                             "normalize": True})
    glossy = GraphNode(name="Diffuse BSDF", type="ShaderNodeBsdfDiffuse",
                       inputs={"Color": [0.8, 0.8, 0.8, 1.0], "Roughness": 0.0})
    mix = GraphNode(name="Mix Shader", type="ShaderNodeMixShader", inputs={"Fac": fac})
    return MaterialGraph(nodes=[OUT, mix, _principled(), glossy, noise], links=[
        _link("Mix Shader", "Shader", "Material Output", "Surface"),
        _link("Principled BSDF", "BSDF", "Mix Shader", "Shader"),
        _link("Diffuse BSDF", "BSDF", "Mix Shader", "Shader_001"),
        _link("Noise Texture", "Fac", "Diffuse BSDF", "Roughness")], blender="5.0.1")


def test_a_shader_mix_at_zero_cuts_off_its_second_shader_and_what_feeds_it():
    shut = _ids(_shader_mix(0.0))
    assert not [i for i in shut if i.startswith(("Diffuse BSDF:", "Noise Texture:"))]
    assert "Principled BSDF:inputs/Roughness" in shut
    open_ = _ids(_shader_mix(0.3))
    assert {"Diffuse BSDF:inputs/Color", "Noise Texture:inputs/Scale"} <= open_
    one = _ids(_shader_mix(1.0))
    assert "Principled BSDF:inputs/Roughness" not in one
    assert "Noise Texture:inputs/Scale" in one


def test_closed_principled_lobes_hide_their_inputs_until_they_open():
    graph = MaterialGraph(nodes=[OUT, _principled()], links=[
        _link("Principled BSDF", "BSDF", "Material Output", "Surface")], blender="5.0.1")
    ids = _ids(graph)
    for gated in ("Coat Tint", "Coat Roughness", "Sheen Tint", "Emission Color",
                  "Subsurface Scale", "Thin Film IOR"):
        assert f"Principled BSDF:inputs/{gated}" not in ids
    assert "Principled BSDF:attrs/subsurface_method" not in ids
    for weight in ("Coat Weight", "Sheen Weight", "Emission Strength", "Subsurface Weight",
                   "Thin Film Thickness", "Roughness"):
        assert f"Principled BSDF:inputs/{weight}" in ids
    opened = MaterialGraph(nodes=[OUT, _principled(**{"Coat Weight": 0.4})],
                           links=graph.links, blender="5.0.1")
    assert "Principled BSDF:inputs/Coat Tint" in _ids(opened)


def test_a_lobe_weight_driven_by_a_texture_counts_as_open():
    noise = GraphNode(name="Noise Texture", type="ShaderNodeTexNoise", inputs={"Scale": 5.0},
                      attrs={"noise_dimensions": "3D", "noise_type": "FBM",
                             "normalize": True})
    p = _principled()
    p = GraphNode(name=p.name, type=p.type, attrs=p.attrs,
                  inputs={k: v for k, v in p.inputs.items() if k != "Coat Weight"})
    graph = MaterialGraph(nodes=[OUT, p, noise], links=[
        _link("Principled BSDF", "BSDF", "Material Output", "Surface"),
        _link("Noise Texture", "Fac", "Principled BSDF", "Coat Weight")], blender="5.0.1")
    assert {"Principled BSDF:inputs/Coat Tint", "Noise Texture:inputs/Scale"} <= _ids(graph)


def test_unary_math_ignores_its_second_value_and_unlinked_nodes_count_for_nothing():
    math = GraphNode(name="Math", type="ShaderNodeMath",
                     inputs={"Value": 0.5, "Value_001": 3.0, "Value_002": 0.0},
                     attrs={"operation": "SQRT", "use_clamp": False})
    stray = GraphNode(name="Noise Texture", type="ShaderNodeTexNoise", inputs={"Scale": 5.0},
                      attrs={"noise_dimensions": "3D", "noise_type": "FBM",
                             "normalize": True})
    graph = MaterialGraph(nodes=[OUT, _principled(), math, stray], links=[
        _link("Principled BSDF", "BSDF", "Material Output", "Surface"),
        _link("Math", "Value", "Principled BSDF", "Roughness")], blender="5.0.1")
    ids = _ids(graph)
    assert "Math:inputs/Value" in ids
    assert not {"Math:inputs/Value_001", "Math:inputs/Value_002"} & ids
    assert not [i for i in ids if i.startswith("Noise Texture")]
    assert "Noise Texture:inputs/Scale" in {p.id for p in mutable(graph)}


def _voronoi(detail: float) -> MaterialGraph:
    vor = GraphNode(name="Voronoi Texture", type="ShaderNodeTexVoronoi",
                    inputs={"Scale": 5.0, "Detail": detail, "Roughness": 0.5,
                            "Lacunarity": 2.0, "Randomness": 1.0, "Smoothness": 1.0,
                            "Exponent": 0.5, "W": 0.0},
                    attrs={"voronoi_dimensions": "3D", "feature": "F1",
                           "distance": "EUCLIDEAN", "normalize": False})
    return MaterialGraph(nodes=[OUT, _principled(), vor], links=[
        _link("Principled BSDF", "BSDF", "Material Output", "Surface"),
        _link("Voronoi Texture", "Distance", "Principled BSDF", "Roughness")],
        blender="5.0.1")


def test_fast_proposals_change_only_what_matters_and_stay_in_blenders_limits():
    graph = _voronoi(0.0)
    ids = _ids(graph)
    assert not {"Voronoi Texture:inputs/Smoothness", "Voronoi Texture:inputs/Exponent",
                "Voronoi Texture:inputs/W"} & ids
    details = []
    for seed in range(300):
        m = mutate(graph, np.random.default_rng(seed), MCMC_FAST)
        assert m.changed, "a fast proposal always changes something"
        assert set(m.changed) <= ids
        details.append(parameter_space_value(m.graph, "Voronoi Texture:inputs/Detail"))
    assert min(details) >= 0.0
    assert max(details) > 0.0
    paper = [parameter_space_value(mutate(graph, np.random.default_rng(s), MCMC).graph,
                                   "Voronoi Texture:inputs/Detail") for s in range(300)]
    assert min(paper) < 0.0, "the paper's proposals leave Blender's range (kept as it was)"


def test_fast_steps_scale_to_narrow_ranges_and_always_move_integers():
    graph = _voronoi(0.0)
    space = {p.id: p for p in parameter_space(graph)}
    rough = space["Voronoi Texture:inputs/Roughness"]
    lo, hi = relevance.valid_range("ShaderNodeTexVoronoi", space["Voronoi Texture:inputs/Detail"])
    assert (lo, hi) == (0.0, 15.0)
    assert rough.range == (0.0, 1.0)
    from matfarm.materials.mutate import _width

    assert _width(0.0, 0.0, 15.0, MCMC_FAST, False) == pytest.approx(0.75)
    assert _width(0.0, 0.0, 15.0, MCMC, False) == pytest.approx(0.05)
    assert _width(2.0, 0.0, 10.0, MCMC_FAST, True) == 1.0
    assert _width(900.0, -1000.0, 1000.0, MCMC_FAST, False) == pytest.approx(180.0)


def parameter_space_value(graph: MaterialGraph, pid: str):
    return {p.id: p.value for p in parameter_space(graph)}[pid]

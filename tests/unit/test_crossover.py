# SPDX-License-Identifier: GPL-3.0-or-later
"""Structural variation on hand-built graphs (no Blender; tests/integration/test_crossover.py
renders crosses of library materials)."""

from __future__ import annotations

import numpy as np

from matfarm.materials.crossover import cross, prune
from matfarm.materials.graph import GraphLink, GraphNode, MaterialGraph, Ramp, RampStop
from matfarm.materials.params import parameter_space
from matfarm.samplers.library import IndexEntry, LibraryIndex, LibrarySampler

_OUT = GraphNode(name="Material Output", type="ShaderNodeOutputMaterial",
                 attrs={"target": "ALL", "is_active_output": True})


def _ramp(colours):
    return GraphNode(name="Color Ramp", type="ShaderNodeValToRGB", ramp=Ramp(
        color_mode="RGB", interpolation="LINEAR", hue_interpolation="NEAR",
        stops=[RampStop(0.0, colours[0]), RampStop(1.0, colours[1])]))


def _noise_material(bump: bool) -> MaterialGraph:
    """Base Color <- ramp (brown) <- Noise; optionally Normal <- Bump <- the same Noise."""
    nodes = [_OUT,
             GraphNode(name="Principled BSDF", type="ShaderNodeBsdfPrincipled",
                       inputs={"Roughness": 0.8, "Metallic": 0.0, "Base Color": [1, 1, 1, 1]},
                       attrs={"distribution": "MULTI_GGX"}),
             _ramp([[0.1, 0.05, 0.0, 1.0], [0.6, 0.4, 0.2, 1.0]]),
             GraphNode(name="Noise Texture", type="ShaderNodeTexNoise", inputs={"Scale": 4.0})]
    links = [GraphLink("Principled BSDF", "BSDF", "Material Output", "Surface"),
             GraphLink("Color Ramp", "Color", "Principled BSDF", "Base Color"),
             GraphLink("Noise Texture", "Fac", "Color Ramp", "Fac")]
    if bump:
        nodes.append(GraphNode(name="Bump", type="ShaderNodeBump", inputs={"Strength": 0.4}))
        links += [GraphLink("Noise Texture", "Fac", "Bump", "Height"),
                  GraphLink("Bump", "Normal", "Principled BSDF", "Normal")]
    return MaterialGraph(nodes=nodes, links=links, blender="5.0.1")


def _voronoi_material() -> MaterialGraph:
    """Base Color <- ramp (grey) <- Voronoi <- Mapping <- Texture Coordinate; glossy."""
    nodes = [_OUT,
             GraphNode(name="Principled BSDF", type="ShaderNodeBsdfPrincipled",
                       inputs={"Roughness": 0.1, "Metallic": 1.0},
                       attrs={"distribution": "GGX"}),
             _ramp([[0.2, 0.2, 0.2, 1.0], [0.9, 0.9, 0.9, 1.0]]),
             GraphNode(name="Voronoi Texture", type="ShaderNodeTexVoronoi",
                       inputs={"Scale": 9.0}),
             GraphNode(name="Mapping", type="ShaderNodeMapping"),
             GraphNode(name="Texture Coordinate", type="ShaderNodeTexCoord"),
             GraphNode(name="Noise Texture", type="ShaderNodeTexNoise",  # clashes by name
                       inputs={"Scale": 30.0})]
    links = [GraphLink("Principled BSDF", "BSDF", "Material Output", "Surface"),
             GraphLink("Color Ramp", "Color", "Principled BSDF", "Base Color"),
             GraphLink("Voronoi Texture", "Distance", "Color Ramp", "Fac"),
             GraphLink("Mapping", "Vector", "Voronoi Texture", "Vector"),
             GraphLink("Noise Texture", "Fac", "Mapping", "Scale"),
             GraphLink("Texture Coordinate", "Object", "Mapping", "Vector")]
    return MaterialGraph(nodes=nodes, links=links, blender="5.0.1")


def _ops(a, b, seeds=range(12)):
    return {seed: cross(a, b, np.random.default_rng([0, seed])) for seed in seeds}


def test_pattern_cross_puts_b_s_pattern_under_a_s_colours():
    a, b = _noise_material(bump=False), _voronoi_material()
    made = next(c for c in _ops(a, b).values() if c is not None and c.operation == "pattern")
    g = made.graph
    names = {n.name for n in g.nodes}
    assert len(names) == len(g.nodes)  # fresh names
    # b's Noise came in renamed (a's was there), then a's, no longer reaching the output, went
    assert {"Voronoi Texture", "Mapping", "Texture Coordinate", "Noise Texture.001"} <= names
    assert "Noise Texture" not in names
    feed = next(lk for lk in g.links_into("Color Ramp") if lk.to_socket == "Fac")
    assert (feed.from_node, feed.from_socket) == ("Voronoi Texture", "Distance")
    assert g.node("Noise Texture.001").inputs == {"Scale": 30.0}
    assert g.node("Color Ramp").ramp == a.node("Color Ramp").ramp  # a's colours kept
    assert g.node("Principled BSDF") == a.node("Principled BSDF")
    assert prune(g) == g


def test_bump_cross_adds_replaces_and_drops_normal_chains():
    plain, bumpy = _noise_material(bump=False), _noise_material(bump=True)
    added = next(c for c in _ops(plain, bumpy).values() if c and c.operation == "bump")
    assert added.detail == "added"
    normal = next(lk for lk in added.graph.links_into("Principled BSDF")
                  if lk.to_socket == "Normal")
    assert added.graph.node(normal.from_node).type == "ShaderNodeBump"
    dropped = next(c for c in _ops(bumpy, _voronoi_material()).values()
                   if c and c.operation == "bump")
    assert dropped.detail == "dropped"
    assert "Bump" not in {n.name for n in dropped.graph.nodes}
    assert not [lk for lk in dropped.graph.links if lk.to_socket == "Normal"]


def test_bsdf_cross_takes_b_s_setup_but_not_its_colours():
    a, b = _noise_material(bump=False), _voronoi_material()
    made = next(c for c in _ops(a, b).values() if c and c.operation == "bsdf")
    bsdf = made.graph.node("Principled BSDF")
    assert bsdf.inputs["Roughness"] == 0.1 and bsdf.inputs["Metallic"] == 1.0
    assert bsdf.attrs["distribution"] == "GGX"
    assert bsdf.inputs["Base Color"] == [1, 1, 1, 1]  # a colour: a's stays


def test_crosses_are_deterministic_and_valid_parameter_spaces():
    a, b = _noise_material(bump=True), _voronoi_material()
    first, again = _ops(a, b), _ops(a, b)
    assert first == again
    assert {c.operation for c in first.values() if c} == {"pattern", "bump", "bsdf"}
    for c in first.values():
        assert c is not None
        parameter_space(c.graph)  # every value is still addressable
        for lk in c.graph.links:
            assert {lk.from_node, lk.to_node} <= {n.name for n in c.graph.nodes}
    assert cross(a, MaterialGraph(nodes=b.nodes, links=b.links, blender="3.3"),
                 np.random.default_rng(0)) is None  # different Blender levels never mix


def _index():
    graphs = [("a/noise", _noise_material(True)), ("b/voronoi", _voronoi_material()),
              ("c/plain", _noise_material(False))]
    return LibraryIndex(metric="m", entries=tuple(
        IndexEntry(key=k, source=f"# {k}", graph=g, loss=float(i))
        for i, (k, g) in enumerate(graphs)))


def test_sampler_interleaves_crosses_and_can_turn_them_off():
    sampler = LibrarySampler(_index(), top=3, cross_every=3)
    origins = [sampler.candidate(i, 7).origin for i in range(12)]
    assert origins[:3] == ["library:a/noise", "library:b/voronoi", "library:c/plain"]
    for i, origin in enumerate(origins[3:], start=3):
        kind = "cross" if (i - 3) % 3 == 2 else "aug"
        assert origin.startswith(f"{kind}:") and origin.endswith(f"#7.{i}"), origin
    assert origins[5].startswith("cross:c/plain+")
    assert [sampler.candidate(i, 7) for i in range(12)] == \
        [LibrarySampler(_index(), top=3).candidate(i, 7) for i in range(12)]
    plain = LibrarySampler(_index(), top=3, cross_every=0)
    assert all(not plain.candidate(i, 7).origin.startswith("cross:") for i in range(12))

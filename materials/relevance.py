# SPDX-License-Identifier: GPL-3.0-or-later
"""Which parameters of a material can change its render.

A parameter matters when the material output can read it. Starting at the active material
output (its Surface, Volume and Displacement inputs), a node's input counts only when it is

- **available**: Blender enables it in the node's current modes. Which inputs each mode
  combination switches off (a Mix node in float mode ignores its colour and vector sockets, a
  unary Math operation its second value, Voronoi its Smoothness outside Smooth F1) is Blender's
  own answer, asked of every combination (``materials/data/build_availability.py``);
- **not in a closed lobe**: an input of a Principled lobe whose weight is an unlinked 0
  (``LOBES``: subsurface, coat, sheen, emission, thin film, anisotropy);
- **not on the dead side of a mix**: the B side of a Mix / Mix Shader / MixRGB whose unlinked
  factor is exactly 0, the A side at an unlinked factor of exactly 1 in plain mix mode.

Links count the same way: a node feeds the output only through inputs that count, so a texture
plugged into a closed lobe or a dead mix side (and everything upstream of it) is left out. A
relevant parameter is a node's property (enums, ramps, curves: the mode itself always matters),
a Value/RGB node's output, or a counted, unlinked input of a node the output reaches.

``VALID`` holds the limits Blender's node declarations give sockets whose RNA range is
unbounded (the renderer clamps to them: a Voronoi ``Detail`` of -0.05 renders as 0), from the
declarations of Blender 4.x-5.0 (``node_shader_*.cc``).

Graphs read in Blender 5.0 (``MaterialGraph.blender`` other than ``3.3``) use the availability
table; a 3.3 graph is checked for lobes and mixes only.
"""

from __future__ import annotations

import functools
import json
from pathlib import Path

from matfarm.materials.graph import MaterialGraph
from matfarm.materials.params import Param, parameter_space

AVAILABILITY_FILE = Path(__file__).parent / "data" / "availability-5.0.1.json"
OUTPUT_TYPE = "ShaderNodeOutputMaterial"
LOBES = {
    "ShaderNodeBsdfPrincipled": {
        "Subsurface Weight": ("Subsurface Radius", "Subsurface Scale", "Subsurface IOR",
                              "Subsurface Anisotropy", "attrs/subsurface_method"),
        "Coat Weight": ("Coat Roughness", "Coat IOR", "Coat Tint", "Coat Normal"),
        "Sheen Weight": ("Sheen Roughness", "Sheen Tint"),
        "Emission Strength": ("Emission Color",),
        "Thin Film Thickness": ("Thin Film IOR",),
        "Anisotropic": ("Anisotropic Rotation", "Tangent"),
    },
    "ShaderNodeEmission": {"Strength": ("Color",)},
    "ShaderNodeBackground": {"Strength": ("Color",)},
}
"""Per node type: a weight input -> the inputs (and ``attrs/`` properties) it gates."""
MIXES = {
    # node type: (factor input, A-side inputs' prefix or names, B-side, plain-mix check)
    "ShaderNodeMixShader": ("Fac", ("Shader",), ("Shader_001",)),
    "ShaderNodeMixRGB": ("Fac", ("Color1",), ("Color2",)),
    "ShaderNodeMix": ("Factor_Float", ("A_Float", "A_Vector", "A_Color", "A_Rotation"),
                      ("B_Float", "B_Vector", "B_Color", "B_Rotation")),
}
VALID = {
    "ShaderNodeTexVoronoi": {"Detail": (0.0, 15.0), "Lacunarity": (0.0, 1000.0),
                             "Scale": (-1000.0, 1000.0), "W": (-1000.0, 1000.0)},
    "ShaderNodeTexNoise": {"Detail": (0.0, 15.0), "Lacunarity": (0.0, 1000.0),
                           "Scale": (-1000.0, 1000.0), "W": (-1000.0, 1000.0),
                           "Distortion": (-1000.0, 1000.0)},
    "ShaderNodeTexWave": {"Detail": (0.0, 15.0), "Scale": (-1000.0, 1000.0),
                          "Distortion": (-1000.0, 1000.0), "Detail Scale": (-1000.0, 1000.0)},
    "ShaderNodeTexMagic": {"Scale": (-1000.0, 1000.0), "Distortion": (-1000.0, 1000.0)},
    "ShaderNodeTexBrick": {"Mortar Size": (0.0, 0.125), "Bias": (-1.0, 1.0),
                           "Brick Width": (0.01, 100.0), "Row Height": (0.01, 100.0),
                           "Scale": (-1000.0, 1000.0)},
    "ShaderNodeTexChecker": {"Scale": (-1000.0, 1000.0)},
    "ShaderNodeBump": {"Distance": (0.0, 1000.0)},
    "ShaderNodeBsdfPrincipled": {"Coat IOR": (1.0, 4.0), "Thin Film Thickness": (0.0, 100000.0),
                                 "Subsurface Scale": (0.0, 10.0)},
}
"""Declared limits (node type -> input -> (lo, hi)) where the ranges table has none."""


@functools.cache
def availability() -> dict[str, dict]:
    """The availability table of Blender 5.0 (node type -> attrs and disabled inputs)."""
    return json.loads(AVAILABILITY_FILE.read_text(encoding="utf-8"))["nodes"]


def disabled_inputs(graph: MaterialGraph, name: str) -> frozenset[str]:
    """Inputs of node ``name`` that Blender switches off in its current modes."""
    if graph.blender == "3.3":
        return frozenset()
    node = graph.node(name)
    entry = availability().get(node.type)
    if entry is None:
        return frozenset()
    key = "|".join(str(node.attrs.get(a, "")) for a in entry["attrs"])
    return frozenset(entry["disabled"].get(key, ()))


def _unlinked_value(graph: MaterialGraph, name: str, ident: str, linked: set) -> float | None:
    if (name, ident) in linked:
        return None
    value = graph.node(name).inputs.get(ident)
    return float(value) if isinstance(value, (int, float)) and not isinstance(value, bool) \
        else None


def closed_inputs(graph: MaterialGraph, name: str, linked: set) -> set[str]:
    """Inputs (and ``attrs/`` properties) of node ``name`` whose value cannot reach its
    outputs: unavailable ones, those of closed lobes and of a dead mix side."""
    node = graph.node(name)
    out = set(disabled_inputs(graph, name))
    for weight, gated in LOBES.get(node.type, {}).items():
        if _unlinked_value(graph, name, weight, linked) == 0.0:
            out.update(gated)
    mix = MIXES.get(node.type)
    if mix is not None:
        factor, a_side, b_side = mix
        fac = _unlinked_value(graph, name, factor, linked)
        if node.type == "ShaderNodeMix" and node.attrs.get("factor_mode") == "NON_UNIFORM":
            fac = None
        plain = node.attrs.get("blend_type", "MIX") == "MIX"
        if fac == 0.0:
            out.update(b_side)
        elif fac == 1.0 and plain:
            out.update(a_side)
    return out


def reached(graph: MaterialGraph) -> dict[str, set[str]]:
    """Node name -> its closed inputs, for every node the active output can read."""
    out_node = graph.output_node()
    if out_node is None:
        return {}
    linked = {(lk.to_node, lk.to_socket) for lk in graph.links}
    into: dict[str, list] = {}
    for lk in graph.links:
        into.setdefault(lk.to_node, []).append(lk)
    seen: dict[str, set[str]] = {}
    todo = [out_node.name]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen[name] = closed_inputs(graph, name, linked)
        todo += [lk.from_node for lk in into.get(name, []) if lk.to_socket not in seen[name]]
    return seen


def relevant(graph: MaterialGraph, space: list[Param] | None = None) -> list[Param]:
    """The mutable parameters of ``graph`` that can change its render, in parameter order."""
    space = parameter_space(graph) if space is None else space
    canon = graph.canonical_names()
    closed = {canon[name]: shut for name, shut in reached(graph).items()}
    out = []
    for p in space:
        if not p.mutable or p.node not in closed:
            continue
        shut = closed[p.node]
        if (p.kind == "input" and p.key in shut) or (p.kind == "attr"
                                                     and f"attrs/{p.key}" in shut):
            continue
        out.append(p)
    return out


def valid_range(node_type: str, param: Param) -> tuple[float, float] | None:
    """``param``'s range cut to Blender's declared limits (``VALID``) where it has them (a
    value outside them renders as the limit, so a proposal may move it in)."""
    if param.range is None:
        return None
    lo, hi = param.range
    limit = VALID.get(node_type, {}).get(param.key) if param.kind == "input" else None
    if limit is None:
        return lo, hi
    return max(lo, limit[0]), min(hi, limit[1])


def node_types(graph: MaterialGraph) -> dict[str, str]:
    """Canonical node name -> node type."""
    canon = graph.canonical_names()
    return {canon[n.name]: n.type for n in graph.nodes}

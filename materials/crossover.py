# SPDX-License-Identifier: GPL-3.0-or-later
"""Structural variation: new graphs that recombine two library materials.

:func:`cross` makes material ``a`` a different structure, taken from material ``b``, by one of
three operations (:data:`OPERATIONS`):

- ``pattern``: a colour ramp of ``a`` that sets its surface colour gets its ``Fac`` from a copy
  of the subgraph that drives a ramp of ``b`` (``b``'s pattern in ``a``'s colours);
- ``bump``: ``a``'s BSDF gets a copy of ``b``'s normal chain (the subgraph into ``b``'s BSDF
  ``Normal``), in place of its own if it had one; where ``b`` has none and ``a`` has, ``a``'s
  is dropped;
- ``bsdf``: ``a``'s Principled BSDF takes ``b``'s Principled set-up: every unlinked input that
  is not a colour (roughness, metallic, specular, coat, sheen, subsurface weights...) and its
  distribution and subsurface method.

Copied nodes get fresh names the way Blender names them (``Noise Texture.001``); nodes that no
longer reach the output are removed. The choice of operation, ramp and socket comes from the
generator passed in, so a cross is deterministic in the job's ``(seed, i)``. A cross is a
candidate like any other: rendered, judged valid or not by the same rule.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import msgspec
import numpy as np

from matfarm.materials import compat
from matfarm.materials.graph import GraphLink, GraphNode, MaterialGraph
from matfarm.materials.recolour import colour_sources

OPERATIONS = ("pattern", "bump", "bsdf")
_SUFFIX = re.compile(r"\.\d{3,}$")
_PRINCIPLED = "ShaderNodeBsdfPrincipled"
_BSDF_ATTRS = ("distribution", "subsurface_method")


@dataclass(frozen=True)
class Cross:
    """A recombined graph and what was done."""

    graph: MaterialGraph
    operation: str
    detail: str


def _upstream(graph: MaterialGraph, links: list[GraphLink]) -> set[str]:
    """Names of the nodes that feed ``links`` (their sources and everything above)."""
    return graph.upstream([lk.from_node for lk in links])


def prune(graph: MaterialGraph) -> MaterialGraph:
    """``graph`` without the nodes (and their links) that do not reach the output."""
    out = graph.output_node()
    if out is None:
        return graph
    live = _upstream(graph, graph.links_into(out.name)) | {out.name}
    return MaterialGraph(nodes=[n for n in graph.nodes if n.name in live],
                         links=[lk for lk in graph.links
                                if lk.from_node in live and lk.to_node in live],
                         blender=graph.blender)


def _fresh(name: str, used: set[str]) -> str:
    base = _SUFFIX.sub("", name)
    if base not in used:
        return base
    k = 1
    while f"{base}.{k:03d}" in used:
        k += 1
    return f"{base}.{k:03d}"


def _copy(src: MaterialGraph, names: set[str], into: MaterialGraph,
          ) -> tuple[list[GraphNode], list[GraphLink], dict[str, str]]:
    """Copies of ``src``'s nodes ``names`` and the links among them, renamed to fit ``into``."""
    used = {n.name for n in into.nodes}
    rename: dict[str, str] = {}
    nodes = []
    for node in src.nodes:
        if node.name in names:
            rename[node.name] = _fresh(node.name, used)
            used.add(rename[node.name])
            nodes.append(msgspec.structs.replace(node, name=rename[node.name]))
    links = [GraphLink(rename[lk.from_node], lk.from_socket, rename[lk.to_node], lk.to_socket)
             for lk in src.links if lk.from_node in names and lk.to_node in names]
    return nodes, links, rename


def _live_bsdf(graph: MaterialGraph) -> GraphNode | None:
    live = _upstream(graph, [lk for lk in graph.links
                             if lk.to_node == getattr(graph.output_node(), "name", None)])
    for node in graph.nodes:
        if node.name in live and node.type.startswith("ShaderNodeBsdf"):
            return node
    return None


def _fed_ramps(graph: MaterialGraph, colour_only: bool) -> list[tuple[str, GraphLink]]:
    """(ramp name, the link into its Fac) for the ramps whose Fac is linked."""
    wanted = set(colour_sources(graph)) if colour_only else None
    out = []
    for node in graph.nodes:
        if node.type != "ShaderNodeValToRGB" or (wanted is not None and node.name not in wanted):
            continue
        into = [lk for lk in graph.links_into(node.name) if lk.to_socket == "Fac"]
        if into:
            out.append((node.name, into[0]))
    return out


def _pattern(a: MaterialGraph, b: MaterialGraph, rng: np.random.Generator) -> Cross | None:
    mine, theirs = _fed_ramps(a, True), _fed_ramps(b, False)
    if not mine or not theirs:
        return None
    ramp, old = mine[int(rng.integers(len(mine)))]
    source_ramp, feed = theirs[int(rng.integers(len(theirs)))]
    nodes, links, rename = _copy(b, _upstream(b, [feed]), a)
    new = GraphLink(rename[feed.from_node], feed.from_socket, ramp, "Fac")
    graph = MaterialGraph(nodes=[*a.nodes, *nodes],
                          links=[*(lk for lk in a.links if lk != old), *links, new],
                          blender=a.blender)
    return Cross(prune(graph), "pattern", f"{ramp} <- {source_ramp}")


def _normal_link(graph: MaterialGraph, bsdf: GraphNode) -> GraphLink | None:
    return next((lk for lk in graph.links_into(bsdf.name) if lk.to_socket == "Normal"), None)


def _bump(a: MaterialGraph, b: MaterialGraph, rng: np.random.Generator) -> Cross | None:
    del rng  # nothing to choose: one BSDF each
    mine, theirs = _live_bsdf(a), _live_bsdf(b)
    if mine is None or theirs is None or not _has_input(a, mine, "Normal"):
        return None
    old, feed = _normal_link(a, mine), _normal_link(b, theirs)
    if feed is None:
        if old is None:
            return None
        graph = MaterialGraph(nodes=a.nodes, links=[lk for lk in a.links if lk != old],
                              blender=a.blender)
        return Cross(prune(graph), "bump", "dropped")
    nodes, links, rename = _copy(b, _upstream(b, [feed]), a)
    new = GraphLink(rename[feed.from_node], feed.from_socket, mine.name, "Normal")
    graph = MaterialGraph(nodes=[*a.nodes, *nodes],
                          links=[*(lk for lk in a.links if lk != old), *links, new],
                          blender=a.blender)
    return Cross(prune(graph), "bump", "replaced" if old is not None else "added")


def _has_input(graph: MaterialGraph, node: GraphNode, socket: str) -> bool:
    layouts = compat.layouts_33() if graph.blender == "3.3" else compat.layouts_current()
    layout = layouts.get(node.type)
    return layout is not None and layout.input_by_key(socket) is not None


def _bsdf(a: MaterialGraph, b: MaterialGraph, rng: np.random.Generator) -> Cross | None:
    del rng
    mine, theirs = _live_bsdf(a), _live_bsdf(b)
    if mine is None or theirs is None or mine.type != _PRINCIPLED or theirs.type != _PRINCIPLED:
        return None
    linked = {lk.to_socket for lk in a.links_into(mine.name)}
    inputs = dict(mine.inputs)
    for key, value in theirs.inputs.items():
        colour = isinstance(value, list) and len(value) == 4
        if key not in linked and not colour and key in inputs:
            inputs[key] = value
    attrs = dict(mine.attrs)
    for key in _BSDF_ATTRS:
        if key in theirs.attrs:
            attrs[key] = theirs.attrs[key]
    if inputs == mine.inputs and attrs == mine.attrs:
        return None
    node = msgspec.structs.replace(mine, inputs=inputs, attrs=attrs)
    graph = msgspec.structs.replace(a, nodes=[node if n.name == mine.name else n
                                              for n in a.nodes])
    return Cross(graph, "bsdf", f"{mine.name} <- {theirs.name}")


_OPS = {"pattern": _pattern, "bump": _bump, "bsdf": _bsdf}


def cross(a: MaterialGraph, b: MaterialGraph, rng: np.random.Generator) -> Cross | None:
    """``a`` recombined with ``b`` by one operation (the generator picks which; the others are
    tried in turn when it does not apply); ``None`` when none applies."""
    if a.blender != b.blender:
        return None
    a, b = a.without_reroutes(), b.without_reroutes()
    first = int(rng.integers(len(OPERATIONS)))
    for k in range(len(OPERATIONS)):
        made = _OPS[OPERATIONS[(first + k) % len(OPERATIONS)]](a, b, rng)
        if made is not None and made.graph != a:
            return made
    return None

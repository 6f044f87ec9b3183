# SPDX-License-Identifier: GPL-3.0-or-later
"""A material as data: the node graph a program built, without bpy.

The render worker reads a real node tree into a :class:`MaterialGraph` (``workers/describe.py``);
everything after that (parameter spaces, mutation, transpiling back to a program) works on this
value object in plain Python. Sockets are keyed by identifier, values are plain JSON types.
"""

from __future__ import annotations

import re
from typing import Union

import msgspec

GRAPH_SCHEMA_VERSION = 1
Value = Union[bool, int, float, str, list[float]]  # noqa: UP007 - msgspec needs a real Union


class RampStop(msgspec.Struct, frozen=True):
    """One colour-ramp stop."""

    position: float
    color: list[float]


class Ramp(msgspec.Struct, frozen=True):
    """A colour ramp (ShaderNodeValToRGB)."""

    color_mode: str
    interpolation: str
    hue_interpolation: str
    stops: list[RampStop]


class CurveMap(msgspec.Struct, frozen=True):
    """A curve mapping (RGB, Vector and Float Curve nodes): points of each curve."""

    use_clip: bool
    curves: list[list[list[float]]]
    """Per curve, its points as [x, y]."""


class GraphNode(msgspec.Struct, frozen=True):
    """One node with every value it holds."""

    name: str
    """Unique node name in the tree."""
    type: str
    """bl_idname in the running Blender."""
    inputs: dict[str, Value] = {}
    """Unlinked input values by socket identifier."""
    outputs: dict[str, Value] = {}
    """Output values that are parameters (Value and RGB nodes)."""
    attrs: dict[str, Value] = {}
    """Node properties (enums, booleans, numbers, strings)."""
    ramp: Ramp | None = None
    curves: CurveMap | None = None
    group: str | None = None
    """Node-group name of a group node."""
    label: str = ""


class GraphLink(msgspec.Struct, frozen=True):
    """A link from an output socket to an input socket (identifiers)."""

    from_node: str
    from_socket: str
    to_node: str
    to_socket: str


class MaterialGraph(msgspec.Struct, frozen=True):
    """A whole material node tree."""

    nodes: list[GraphNode]
    links: list[GraphLink]
    blender: str = ""
    """Blender version the graph was read in."""
    schema_version: int = GRAPH_SCHEMA_VERSION

    def node(self, name: str) -> GraphNode:
        """The node called ``name``."""
        for n in self.nodes:
            if n.name == name:
                return n
        raise KeyError(name)

    def links_into(self, name: str) -> list[GraphLink]:
        """Links that end at node ``name``."""
        return [lk for lk in self.links if lk.to_node == name]

    def upstream(self, names: list[str]) -> set[str]:
        """``names`` and every node that feeds them, directly or through others."""
        seen: set[str] = set()
        todo = list(names)
        while todo:
            name = todo.pop()
            if name not in seen:
                seen.add(name)
                todo += [lk.from_node for lk in self.links_into(name)]
        return seen

    def output_node(self) -> GraphNode | None:
        """The material output the graph renders through."""
        outs = [n for n in self.nodes if n.type == "ShaderNodeOutputMaterial"]
        active = [n for n in outs if n.attrs.get("is_active_output", True)]
        return (active or outs or [None])[0]

    def reachable_order(self) -> list[GraphNode]:
        """Nodes in DFS pre-order from the output (inputs in socket order), then the rest."""
        order: list[str] = []
        by_target: dict[str, list[GraphLink]] = {}
        for lk in self.links:
            by_target.setdefault(lk.to_node, []).append(lk)

        def visit(name: str) -> None:
            if name in order:
                return
            order.append(name)
            for lk in by_target.get(name, []):
                visit(lk.from_node)

        out = self.output_node()
        if out is not None:
            visit(out.name)
        return [self.node(n) for n in order] + [n for n in self.nodes if n.name not in order]

    def without_reroutes(self) -> MaterialGraph:
        """The graph with frames dropped and reroutes bypassed (links reconnected)."""
        reroutes = {n.name for n in self.nodes if n.type == "NodeReroute"}
        frames = {n.name for n in self.nodes if n.type == "NodeFrame"}
        if not reroutes and not frames:
            return self
        feed = {lk.to_node: lk for lk in self.links if lk.to_node in reroutes}

        def source(lk: GraphLink, depth: int = 0) -> GraphLink | None:
            if lk.from_node not in reroutes:
                return lk
            up = feed.get(lk.from_node)
            return None if up is None or depth > len(reroutes) else source(up, depth + 1)

        links = []
        for lk in self.links:
            if lk.to_node in reroutes:
                continue
            src = source(lk)
            if src is not None:
                links.append(GraphLink(from_node=src.from_node, from_socket=src.from_socket,
                                       to_node=lk.to_node, to_socket=lk.to_socket))
        nodes = [n for n in self.nodes if n.name not in reroutes | frames]
        return MaterialGraph(nodes=nodes, links=links, blender=self.blender)

    def canonical_names(self) -> dict[str, str]:
        """Node name -> the name it gets when the graph is rebuilt in DFS order.

        Blender names new nodes ``Base``, ``Base.001``... in creation order; transpiled
        programs create nodes in DFS order from the output, so these names are the same for a
        program, its transpiled form and every mutation of it (parameter ids use them).
        """
        seen: dict[str, int] = {}
        out = {}
        for node in self.reachable_order():
            base = _SUFFIX.sub("", node.name)
            n = seen.get(base, 0)
            seen[base] = n + 1
            out[node.name] = base if n == 0 else f"{base}.{n:03d}"
        return out


_SUFFIX = re.compile(r"\.\d{3,}$")

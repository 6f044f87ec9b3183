# SPDX-License-Identifier: GPL-3.0-or-later
"""Graph -> program: the ``named`` dialect (current Blender, sockets by identifier).

A ``named`` program is what matfarm writes for people: nodes in DFS order from the material
output, links and values addressed by socket identifier, every value that differs from the
running Blender's default (so defaults are pinned by the header's Blender version), floats in the
shortest form that reads back to the same float32. Running it and reading the tree back gives
the same graph, and transpiling that graph gives the same text (a fixed point).
"""

from __future__ import annotations

import keyword
import re
from typing import Any

import numpy as np

from matfarm.materials import compat
from matfarm.materials.graph import GraphNode, MaterialGraph

TRANSPILER_VERSION = "1"
_DEFAULT_RAMP = [(0.0, [0.0, 0.0, 0.0, 1.0]), (1.0, [1.0, 1.0, 1.0, 1.0])]


def literal(value: Any) -> str:
    """A Python literal for a node value (floats shortest-exact in float32)."""
    if isinstance(value, bool) or value is None:
        return repr(value)
    if isinstance(value, int):
        return repr(value)
    if isinstance(value, float):
        text = np.format_float_positional(np.float32(value), unique=True, trim="0")
        return text if "." in text else text + ".0"
    if isinstance(value, str):
        return repr(value)
    return "[" + ", ".join(literal(v) for v in value) + "]"


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) or isinstance(b, float):
        try:
            return np.float32(a) == np.float32(b)
        except (TypeError, ValueError):
            return False
    return a == b


def var_names(graph: MaterialGraph) -> dict[str, str]:
    """A unique Python identifier per node name."""
    names: dict[str, str] = {}
    used: set[str] = {"bpy", "material", "nodes", "links"}
    for node in graph.reachable_order():
        base = re.sub(r"\W+", "_", (node.label or node.name).lower()).strip("_") or "node"
        if base[0].isdigit() or keyword.iskeyword(base):
            base = f"n_{base}"
        name, i = base, 1
        while name in used:
            name, i = f"{base}_{i}", i + 1
        used.add(name)
        names[node.name] = name
    return names


def _defaults(node: GraphNode) -> tuple[dict[str, Any], dict[str, Any]]:
    layout = compat.layouts_current().get(node.type)
    if layout is None:
        return {}, {}
    inputs = {s.identifier: s.default for s in layout.inputs}
    attrs = {k: v.get("default") for k, v in layout.properties.items()}
    return inputs, attrs


def _node_values(var: str, node: GraphNode) -> list[str]:
    d_in, d_attr = _defaults(node)
    lines = []
    for key, value in node.attrs.items():  # attributes first: they enable sockets
        if key not in d_attr or not _same(value, d_attr[key]):
            lines.append(f"{var}.{key} = {literal(value)}")
    for ident, value in node.inputs.items():
        if ident not in d_in or not _same(value, d_in[ident]):
            lines.append(f"{var}.inputs[{ident!r}].default_value = {literal(value)}")
    for ident, value in node.outputs.items():
        lines.append(f"{var}.outputs[{ident!r}].default_value = {literal(value)}")
    if node.ramp is not None:
        lines += _ramp_lines(var, node)
    if node.curves is not None:
        lines += _curve_lines(var, node)
    return lines


def _ramp_lines(var: str, node: GraphNode) -> list[str]:
    ramp, out = node.ramp, []
    for key, default in (("color_mode", "RGB"), ("interpolation", "LINEAR"),
                         ("hue_interpolation", "NEAR")):
        if getattr(ramp, key) != default:
            out.append(f"{var}.color_ramp.{key} = {literal(getattr(ramp, key))}")
    stops = ramp.stops
    for i, stop in enumerate(stops):
        if i >= len(_DEFAULT_RAMP):
            out.append(f"{var}.color_ramp.elements.new({literal(stop.position)})")
            out.append(f"{var}.color_ramp.elements[{i}].color = {literal(stop.color)}")
            continue
        pos, color = _DEFAULT_RAMP[i]
        if not _same(stop.position, pos):
            out.append(f"{var}.color_ramp.elements[{i}].position = {literal(stop.position)}")
        if not _same(stop.color, color):
            out.append(f"{var}.color_ramp.elements[{i}].color = {literal(stop.color)}")
    if len(stops) < len(_DEFAULT_RAMP):
        out.append(f"{var}.color_ramp.elements.remove({var}.color_ramp.elements[1])")
    return out


def _curve_lines(var: str, node: GraphNode) -> list[str]:
    layout = compat.layouts_current().get(node.type)
    default = (layout.curve_mapping or {}).get("curves", []) if layout else []
    out = []
    if node.curves.use_clip is not True:
        out.append(f"{var}.mapping.use_clip = {literal(node.curves.use_clip)}")
    for c, points in enumerate(node.curves.curves):
        base = default[c] if c < len(default) else []
        for j, pt in enumerate(points):
            ref = f"{var}.mapping.curves[{c}].points"
            if j < len(base):
                if not _same(pt, base[j]):
                    out.append(f"{ref}[{j}].location = {literal(pt)}")
            else:
                out.append(f"{ref}.new({literal(pt[0])}, {literal(pt[1])})")
    return out


def to_named(graph: MaterialGraph) -> str:
    """The ``named``-dialect program of ``graph``."""
    order = graph.reachable_order()
    names = var_names(graph)
    version = graph.blender or "5.0"
    lines = [f"# matfarm: dialect=named blender={version} transpiler={TRANSPILER_VERSION}",
             "import bpy", "", "",
             "def shader_material(material: bpy.types.Material):",
             "    nodes = material.node_tree.nodes",
             "    links = material.node_tree.links", "", "    # Create nodes"]
    for node in order:
        lines.append(f"    {names[node.name]} = nodes.new({node.type!r})")
        if node.group:
            lines.append(f"    {names[node.name]}.node_tree = bpy.data.node_groups"
                         f"[{node.group!r}]")
    lines += ["", "    # Create links to connect nodes"]
    for node in order:
        for lk in graph.links_into(node.name):
            lines.append(f"    links.new({names[lk.from_node]}.outputs[{lk.from_socket!r}],"
                         f" {names[lk.to_node]}.inputs[{lk.to_socket!r}])")
    lines += ["", "    # Set parameters for each node"]
    for node in order:
        lines += [f"    {x}" for x in _node_values(names[node.name], node)]
    return "\n".join(lines) + "\n"

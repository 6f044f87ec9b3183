# SPDX-License-Identifier: GPL-3.0-or-later
"""Graph -> program, in two dialects.

``named`` (default) is what matfarm writes for people: nodes in DFS order from the material
output, links and values addressed by socket identifier, every value that differs from the
running Blender's default (so defaults are pinned by the header's Blender version), floats in the
shortest form that reads back to the same float32. Running it and reading the tree back gives
the same graph, and transpiling that graph gives the same text (a fixed point).

``vlmaterial`` is VLMaterial's training format (REFERENCE 1-2): Blender 3.3 node types and
socket *indices*, only values that differ from the 3.3 defaults, DFS pre-order from the output,
sockets before attributes (alphabetical), floats rounded as the paper does (|v| < 1: three
decimals, else three significant digits, halves away from zero), no header. It is written from a
3.3-level graph: the program-level record of a 3.3 program, or a current graph mapped back by
:mod:`matfarm.materials.downgrade`. Unlike the paper's transpiler, ramps and curves with fewer
points than the default are reproduced (the paper silently kept the default's extra point).

``TRANSPILER_VERSION`` changes whenever the text written for the same graph changes; see
``materials/CHANGELOG.md``.
"""

from __future__ import annotations

import keyword
import math
import re
from decimal import ROUND_HALF_UP, Decimal
from typing import Any

import numpy as np

from matfarm.materials import compat
from matfarm.materials.graph import GraphNode, MaterialGraph

TRANSPILER_VERSION = "2"
DIALECTS = ("named", "vlmaterial")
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


def _curve_lines(var: str, node: GraphNode, layouts: Any = None) -> list[str]:
    layout = (layouts or compat.layouts_current()).get(node.type)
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


def _create_lines(order: list[GraphNode], names: dict[str, str]) -> list[str]:
    """The ``# Create nodes`` section (group nodes get their node group right away)."""
    lines = []
    for node in order:
        lines.append(f"    {names[node.name]} = nodes.new({node.type!r})")
        if node.group:
            lines.append(f"    {names[node.name]}.node_tree = bpy.data.node_groups"
                         f"[{node.group!r}]")
    return lines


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
    lines += _create_lines(order, names)
    lines += ["", "    # Create links to connect nodes"]
    for node in order:
        for lk in graph.links_into(node.name):
            lines.append(f"    links.new({names[lk.from_node]}.outputs[{lk.from_socket!r}],"
                         f" {names[lk.to_node]}.inputs[{lk.to_socket!r}])")
    lines += ["", "    # Set parameters for each node"]
    for node in order:
        lines += [f"    {x}" for x in _node_values(names[node.name], node)]
    return "\n".join(lines) + "\n"


# -- vlmaterial ---------------------------------------------------------------------------------

def paper_round(value: float) -> float:
    """VLMaterial's float rounding: |v| < 1 to 3 decimals, else 3 significant digits."""
    if value == 0.0 or not math.isfinite(value):
        return value
    d = Decimal(repr(float(value)))
    step = Decimal("0.001") if abs(value) < 1 else Decimal(1).scaleb(d.adjusted() - 2)
    return float(d.quantize(step, rounding=ROUND_HALF_UP))


def vl_literal(value: Any) -> str:
    """A literal in the paper's format (rounded floats, lists for vectors and colours)."""
    if isinstance(value, float):
        return repr(paper_round(value))
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(vl_literal(v) for v in value) + "]"
    return literal(value)


# Default node names of Blender 3.3 where the current Blender names the node differently.
_NAMES_33 = {"ShaderNodeMixRGB": "Mix", "ShaderNodeValToRGB": "ColorRamp",
             "ShaderNodeTexMusgrave": "Musgrave Texture", "ShaderNodeBsdfVelvet": "Velvet BSDF",
             "ShaderNodeBsdfGlossy": "Glossy BSDF", "ShaderNodeCombineRGB": "Combine RGB",
             "ShaderNodeSeparateRGB": "Separate RGB", "ShaderNodeCombineHSV": "Combine HSV",
             "ShaderNodeSeparateHSV": "Separate HSV"}
_NAMES_CURRENT = {"Mix (Legacy)", "Color Ramp", "Noise Texture", "Sheen BSDF", "Glossy BSDF",
                  "Anisotropic BSDF", "Combine Color", "Separate Color", "Mix"}


def vl_var_names(graph: MaterialGraph) -> dict[str, str]:
    """The paper's variable names: label, else Math/VectorMath operation, else node name up to
    the first '.'; snake case; keywords prefixed ``op_``; duplicates ``_1``, ``_2``..."""
    names: dict[str, str] = {}
    used: dict[str, int] = {}
    for node in graph.reachable_order():
        if node.label:
            raw = node.label
        elif isinstance(node.attrs.get("operation"), str):
            raw = node.attrs["operation"]
        else:
            raw = node.name.split(".")[0]
            if node.type in _NAMES_33 and raw in _NAMES_CURRENT:
                raw = _NAMES_33[node.type]
        base = re.sub(r"[^0-9a-zA-Z]+", "_", raw.lower()).strip("_") or "node"
        if keyword.iskeyword(base) or base in ("bpy", "material", "nodes", "links"):
            base = f"op_{base}"
        if base[0].isdigit():
            base = f"n_{base}"
        count = used.get(base, 0)
        used[base] = count + 1
        names[node.name] = base if count == 0 else f"{base}_{count}"
    return names


def _index(sockets: Any, ident: str) -> str:
    for i, s in enumerate(sockets):
        if s.identifier == ident:
            return str(i)
    return repr(ident)  # group sockets: no fixed layout, addressed by identifier


def _vl_values(var: str, node: GraphNode) -> list[str]:
    layout = compat.layouts_33().get(node.type)
    lines = []
    inputs = layout.inputs if layout else ()
    defaults = {s.identifier: s.default for s in inputs}
    for ident, value in node.inputs.items():
        if ident in defaults and _same(value, defaults[ident]):
            continue
        lines.append(f"{var}.inputs[{_index(inputs, ident)}].default_value = {vl_literal(value)}")
    for ident, value in node.outputs.items():
        outs = layout.outputs if layout else ()
        lines.append(f"{var}.outputs[{_index(outs, ident)}].default_value ="
                     f" {vl_literal(value)}")
    props = layout.properties if layout else {}
    for key in sorted(node.attrs):
        value = node.attrs[key]
        if key not in props or _same(value, props[key].get("default")):
            continue
        lines.append(f"{var}.{key} = {vl_literal(value)}")
    if node.ramp is not None:
        lines += [_round_line(x) for x in _ramp_lines(var, node)]
    if node.curves is not None:
        lines += [_round_line(x) for x in _curve_lines(var, node, compat.layouts_33())]
    return lines


_FLOAT = re.compile(r"-?\d+\.\d+(?:e[-+]?\d+)?")


def _round_line(line: str) -> str:
    """A ramp/curve line with its float literals rounded the paper's way."""
    head, sep, tail = line.partition(" = ")
    if not sep:
        head, tail = line.split("(", 1)
        return head + "(" + _FLOAT.sub(lambda m: vl_literal(float(m.group())), tail)
    return head + sep + _FLOAT.sub(lambda m: vl_literal(float(m.group())), tail)


def to_vlmaterial(graph: MaterialGraph) -> str:
    """The ``vlmaterial``-dialect program of a 3.3-level graph (see :mod:`downgrade`)."""
    if graph.blender != "3.3":
        raise ValueError("to_vlmaterial takes a Blender 3.3 graph; use downgrade.to_33 first")
    order = [n for n in graph.reachable_order()]
    out = graph.output_node()
    if out is not None:  # only what the output reaches, as the paper emits
        reach = _reachable(graph, out.name)
        order = [n for n in order if n.name in reach]
    names = vl_var_names(graph)
    l33 = compat.layouts_33()
    lines = ["import bpy", "", "", "def shader_material(material: bpy.types.Material):",
             "    material.use_nodes = True", "    nodes = material.node_tree.nodes",
             "    links = material.node_tree.links", "", "    # Create nodes"]
    lines += _create_lines(order, names)
    lines += ["", "    # Create links to connect nodes"]
    for node in order:
        for lk in graph.links_into(node.name):
            if lk.from_node not in names:
                continue
            src = graph.node(lk.from_node)
            outs = l33[src.type].outputs if src.type in l33 else ()
            ins = l33[node.type].inputs if node.type in l33 else ()
            lines.append(f"    links.new({names[lk.from_node]}.outputs"
                         f"[{_index(outs, lk.from_socket)}], {names[node.name]}.inputs"
                         f"[{_index(ins, lk.to_socket)}])")
    lines += ["", "    # Set parameters for each node"]
    for node in order:
        lines += [f"    {x}" for x in _vl_values(names[node.name], node)]
    return "\n".join(lines) + "\n"


def _reachable(graph: MaterialGraph, start: str) -> set[str]:
    seen, stack = set(), [start]
    while stack:
        name = stack.pop()
        if name in seen:
            continue
        seen.add(name)
        stack += [lk.from_node for lk in graph.links_into(name)]
    return seen


def write_program(graph: MaterialGraph, dialect: str = "named",
                  program_graph: MaterialGraph | None = None) -> tuple[str, list[str]]:
    """``graph`` as a program in ``dialect``, with the approximations that took (vlmaterial).

    ``program_graph`` is the worker's program-level record of a 3.3 program; when given, the
    vlmaterial program is written from it directly (no conversion, nothing lost).
    """
    if dialect == "named":
        return to_named(graph), []
    if dialect != "vlmaterial":
        raise ValueError(f"dialect must be one of {DIALECTS}, got {dialect!r}")
    from matfarm.materials.downgrade import to_33

    if program_graph is not None and program_graph.blender == "3.3":
        return to_vlmaterial(program_graph), []
    down = to_33(graph)
    return to_vlmaterial(down.graph), down.approximations

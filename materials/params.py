# SPDX-License-Identifier: GPL-3.0-or-later
"""The parameter space of a material graph: what can be read, perturbed and written back.

A parameter is one value of one node: an unlinked input socket (float, int, vector, colour,
boolean), the output value of a Value/RGB node, a node attribute (enum, boolean, number), a
colour-ramp field (colour mode, interpolation, hue interpolation, each stop's position and
colour) or a curve point (and the curve's clipping flag). Its id names the node and the value
(``Noise Texture:inputs/Scale``, ``Color Ramp.001:ramp/stops/1/color``). Nodes are named as
they are when the graph is rebuilt in DFS order, so ids are the same for a program, its
transpiled form and its mutations, and readable in ``matfarm params``.

Ranges come from the ranges table of the graph's Blender (``materials/data/ranges-*.json``,
built from RNA by ``materials/data/build_ranges.py``) and are widened to hold the current
value, then capped at +-1e4, as VLMaterial clips to the table range joined with the observed
values. Sockets whose value Blender ignores, Math/VectorMath operations and structural enums
are listed but not ``mutable``.
"""

from __future__ import annotations

import functools
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import msgspec
import numpy as np

from matfarm.materials import compat
from matfarm.materials.graph import CurveMap, GraphNode, MaterialGraph, Ramp, RampStop

DATA_DIR = Path(__file__).parent / "data"
RANGES_FILES = {"3.3": DATA_DIR / "ranges-3.4.1.json", "current": DATA_DIR / "ranges-5.0.1.json"}
LIMIT = 1e4
RAMP_ENUMS = {
    "color_mode": ("RGB", "HSV", "HSL"),
    "interpolation": ("EASE", "CARDINAL", "LINEAR", "B_SPLINE", "CONSTANT"),
    "hue_interpolation": ("NEAR", "FAR", "CW", "CCW"),
}
RAMP_DEFAULTS = {"color_mode": "RGB", "interpolation": "LINEAR", "hue_interpolation": "NEAR"}
_DEFAULT_STOPS = ((0.0, [0.0, 0.0, 0.0, 1.0]), (1.0, [1.0, 1.0, 1.0, 1.0]))


@dataclass(frozen=True, kw_only=True)
class Param:
    """One parameter of a material."""

    id: str
    node: str
    """The node it belongs to, by its canonical name (``MaterialGraph.canonical_names``)."""
    kind: str
    """``input``, ``output``, ``attr``, ``ramp``, ``stop_position``, ``stop_color``,
    ``curve_clip`` or ``curve_point``."""
    key: str
    """Socket identifier, attribute or ramp field name, or ``stop/curve`` index path."""
    type: str
    """``float``, ``int``, ``vector``, ``color``, ``bool``, ``enum`` or ``point``."""
    value: Any
    default: Any = None
    """The node type's default (``None`` where there is none, e.g. added ramp stops)."""
    range: tuple[float, float] | None = None
    items: tuple[str, ...] | None = None
    mutable: bool = True
    note: str = ""
    """Why a parameter is not mutable."""

    @property
    def at_default(self) -> bool:
        """Whether the value equals the node type's default."""
        return self.default is not None and same_value(self.value, self.default)

    def to_json(self) -> dict[str, Any]:
        """A JSON-ready dict."""
        out = {"id": self.id, "node": self.node, "kind": self.kind, "key": self.key,
               "type": self.type, "value": self.value, "default": self.default,
               "at_default": self.at_default, "mutable": self.mutable}
        if self.range is not None:
            out["range"] = list(self.range)
        if self.items is not None:
            out["items"] = list(self.items)
        if self.note:
            out["note"] = self.note
        return out


def same_value(a: Any, b: Any) -> bool:
    """Equal as stored by Blender (floats compared in float32)."""
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same_value(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, bool) or isinstance(b, bool):
        return a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return bool(np.float32(a) == np.float32(b))
    return a == b


@functools.cache
def ranges_table(level: str) -> dict[str, Any]:
    """The ranges table for ``3.3`` or ``current`` graphs."""
    return json.loads(RANGES_FILES[level].read_text(encoding="utf-8"))["nodes"]


def _level(graph: MaterialGraph) -> str:
    return "3.3" if graph.blender == "3.3" else "current"


def _layouts(level: str) -> dict[str, compat.NodeLayout]:
    return compat.layouts_33() if level == "3.3" else compat.layouts_current()


def _span(rng: list[float], value: Any) -> tuple[float, float]:
    vals = value if isinstance(value, list) else [value]
    lo = min([float(rng[0]), *[float(v) for v in vals]])
    hi = max([float(rng[1]), *[float(v) for v in vals]])
    return max(lo, -LIMIT), min(hi, LIMIT)


def _socket_param(node: GraphNode, kind: str, ident: str, value: Any, entry: dict | None,
                  default: Any) -> Param:
    pid = f"{node.name}:{kind}s/{ident}"
    if isinstance(value, bool):
        vtype = "bool"
    elif isinstance(value, int):
        vtype = "int"
    elif isinstance(value, list):
        vtype = "color" if entry and entry.get("kind") == "color" else "vector"
    else:
        vtype = "float"
    base = {"id": pid, "node": node.name, "kind": kind, "key": ident, "type": vtype,
            "value": value, "default": default}
    if entry is None:
        rng = [0.0, 1.0] if vtype == "color" else [-LIMIT, LIMIT]
        return Param(**base, range=None if vtype == "bool" else _span(rng, value))
    if "unused" in entry:
        return Param(**base, mutable=False, note=entry["unused"])
    if vtype == "bool":
        return Param(**base)
    return Param(**base, range=_span(entry.get("range", [-LIMIT, LIMIT]), value))


def _attr_param(node: GraphNode, name: str, value: Any, entry: dict | None,
                default: Any) -> Param | None:
    pid = f"{node.name}:attrs/{name}"
    if entry is None:
        return None  # not a material parameter in this Blender's table (editor state, strings)
    base = {"id": pid, "node": node.name, "kind": "attr", "key": name, "value": value,
            "default": default}
    if "fixed" in entry:
        items = tuple(entry["items"]) if entry.get("items") else None
        vtype = "enum" if isinstance(value, str) else "bool" if isinstance(value, bool) \
            else "int"
        return Param(**base, type=vtype, items=items, mutable=False, note=entry["fixed"])
    kind = entry.get("kind")
    if kind == "enum":
        return Param(**base, type="enum", items=tuple(entry["items"]))
    if kind == "bool":
        return Param(**base, type="bool")
    return Param(**base, type=kind or "float",
                 range=_span(entry.get("range", [-LIMIT, LIMIT]), value))


def _ramp_params(node: GraphNode, ramp: Ramp) -> list[Param]:
    out = []
    for field, items in RAMP_ENUMS.items():
        out.append(Param(id=f"{node.name}:ramp/{field}", node=node.name, kind="ramp", key=field,
                         type="enum", value=getattr(ramp, field),
                         default=RAMP_DEFAULTS[field], items=items))
    for i, stop in enumerate(ramp.stops):
        d_pos, d_col = _DEFAULT_STOPS[i] if i < len(_DEFAULT_STOPS) else (None, None)
        out.append(Param(id=f"{node.name}:ramp/stops/{i}/position", node=node.name,
                         kind="stop_position", key=str(i), type="float", value=stop.position,
                         default=d_pos, range=(0.0, 1.0)))
        out.append(Param(id=f"{node.name}:ramp/stops/{i}/color", node=node.name,
                         kind="stop_color", key=str(i), type="color", value=list(stop.color),
                         default=d_col, range=(0.0, 1.0)))
    return out


def _curve_params(node: GraphNode, curves: CurveMap, layout: compat.NodeLayout | None) -> list:
    default = (layout.curve_mapping or {}).get("curves", []) if layout else []
    flat = [v for c in default for p in c for v in p] or [0.0, 1.0]
    out = [Param(id=f"{node.name}:curves/use_clip", node=node.name, kind="curve_clip",
                 key="use_clip", type="bool", value=curves.use_clip, default=True)]
    for c, points in enumerate(curves.curves):
        base = default[c] if c < len(default) else []
        for j, pt in enumerate(points):
            out.append(Param(id=f"{node.name}:curves/{c}/points/{j}", node=node.name,
                             kind="curve_point", key=f"{c}/{j}", type="point", value=list(pt),
                             default=list(base[j]) if j < len(base) else None,
                             range=_span([min(flat), max(flat)], list(pt))))
    return out


def parameter_space(graph: MaterialGraph) -> list[Param]:
    """Every parameter of ``graph``, nodes in DFS order from the output."""
    level = _level(graph)
    table, layouts = ranges_table(level), _layouts(level)
    out: list[Param] = []
    canon = graph.canonical_names()
    for node in graph.reachable_order():
        node = msgspec.structs.replace(node, name=canon[node.name]) if canon[node.name] != \
            node.name else node
        entry = table.get(node.type, {})
        layout = layouts.get(node.type)
        d_in = {s.identifier: s.default for s in layout.inputs} if layout else {}
        d_out = {s.identifier: s.default for s in layout.outputs} if layout else {}
        for ident, value in node.inputs.items():
            out.append(_socket_param(node, "input", ident, value,
                                     entry.get("inputs", {}).get(ident), d_in.get(ident)))
        for ident, value in node.outputs.items():
            out.append(_socket_param(node, "output", ident, value,
                                     entry.get("outputs", {}).get(ident), d_out.get(ident)))
        props = layout.properties if layout else {}
        for name in sorted(node.attrs):
            p = _attr_param(node, name, node.attrs[name], entry.get("attrs", {}).get(name),
                            props.get(name, {}).get("default"))
            if p is not None:
                out.append(p)
        if node.ramp is not None:
            out += _ramp_params(node, node.ramp)
        if node.curves is not None:
            out += _curve_params(node, node.curves, layout)
    return out


def apply(graph: MaterialGraph, values: dict[str, Any]) -> MaterialGraph:
    """``graph`` with the parameters in ``values`` (id -> new value) replaced."""
    space = {p.id: p for p in parameter_space(graph)}
    unknown = sorted(set(values) - set(space))
    if unknown:
        raise KeyError(f"unknown parameter ids: {', '.join(unknown[:5])}")
    real = {c: n for n, c in graph.canonical_names().items()}
    per_node: dict[str, list[tuple[Param, Any]]] = {}
    for pid, value in values.items():
        per_node.setdefault(real[space[pid].node], []).append((space[pid], value))
    nodes = [_apply_node(n, per_node[n.name]) if n.name in per_node else n for n in graph.nodes]
    return msgspec.structs.replace(graph, nodes=nodes)


def _set_stop(stops: list[RampStop], kind: str, i: int, value: Any) -> None:
    """Change the position (``stop_position``) or the colour (``stop_color``) of stop ``i``."""
    if kind == "stop_position":
        stops[i] = RampStop(float(value), stops[i].color)
    else:
        stops[i] = RampStop(stops[i].position, list(value))


def _apply_node(node: GraphNode, changes: list[tuple[Param, Any]]) -> GraphNode:
    inputs, outputs, attrs = dict(node.inputs), dict(node.outputs), dict(node.attrs)
    ramp, curves = node.ramp, node.curves
    stops = [RampStop(s.position, list(s.color)) for s in ramp.stops] if ramp else []
    ramp_fields = {f: getattr(ramp, f) for f in RAMP_ENUMS} if ramp else {}
    points = [[list(p) for p in c] for c in curves.curves] if curves else []
    use_clip = curves.use_clip if curves else True
    fields = {"input": inputs, "output": outputs, "attr": attrs, "ramp": ramp_fields}
    for p, value in changes:
        if p.kind in fields:
            fields[p.kind][p.key] = value
        elif p.kind in ("stop_position", "stop_color"):
            _set_stop(stops, p.kind, int(p.key), value)
        elif p.kind == "curve_clip":
            use_clip = bool(value)
        elif p.kind == "curve_point":
            c, j = (int(x) for x in p.key.split("/"))
            points[c][j] = list(value)
    if ramp is not None:  # Blender keeps stops sorted by position
        stops.sort(key=lambda s: s.position)
        ramp = Ramp(stops=stops, **ramp_fields)
    if curves is not None:  # and curve points by x
        curves = CurveMap(use_clip=use_clip, curves=[sorted(c, key=lambda pt: pt[0])
                                                     for c in points])
    return msgspec.structs.replace(node, inputs=inputs, outputs=outputs, attrs=attrs, ramp=ramp,
                                   curves=curves)

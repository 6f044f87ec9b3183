# SPDX-License-Identifier: GPL-3.0-or-later
"""A current-Blender graph in Blender 3.3 terms, for the ``vlmaterial`` dialect.

The inverse of :mod:`matfarm.materials.compat`: node types and sockets are mapped back to the
3.3 layouts so that running the result through the 3.3 dialect rebuilds the same tree. Where
3.3 has no way to say what the graph holds (a 5.0-only input set away from what the 3.3
conversion gives, a sheen tint, a coat IOR...), the value is left out and the loss is listed in
:attr:`Downgrade.approximations`; nodes of types 3.3 does not have at all are an error.

A graph read from a 3.3-dialect program needs none of this: the render worker records it in
the program's own terms (``RenderResult.program_graph``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from matfarm.errors import InputError
from matfarm.materials import compat
from matfarm.materials.graph import GraphLink, GraphNode, MaterialGraph

WHITE = [1.0, 1.0, 1.0, 1.0]


class DowngradeError(InputError):
    """The graph uses something Blender 3.3 cannot express at all."""


@dataclass
class Downgrade:
    """The 3.3 graph and what could not be carried over."""

    graph: MaterialGraph
    approximations: list[str] = field(default_factory=list)


def _same(a: Any, b: Any, tol: float = 1e-6) -> bool:
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y, tol) for x, y in zip(a, b, strict=True))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) \
            and not isinstance(a, bool) and not isinstance(b, bool):
        return abs(float(a) - float(b)) <= tol * max(1.0, abs(float(b)))
    return a == b


@dataclass
class _Node:
    """A node being rewritten: 3.3 type, values, and socket renames for its links."""

    src: GraphNode
    type: str
    inputs: dict[str, Any] = field(default_factory=dict)
    attrs: dict[str, Any] = field(default_factory=dict)
    in_map: dict[str, str] = field(default_factory=dict)
    """Current input identifier -> 3.3 identifier (links)."""
    out_map: dict[str, str] = field(default_factory=dict)
    handled: set[str] = field(default_factory=set)
    """Current inputs and attributes a special rule has taken care of."""


class _Downgrader:
    def __init__(self, graph: MaterialGraph) -> None:
        self.graph = graph
        self.l33 = compat.layouts_33()
        self.lcur = compat.layouts_current()
        self.notes: list[str] = []
        self.linked = {(lk.to_node, lk.to_socket) for lk in graph.links}

    def note(self, node: GraphNode, text: str) -> None:
        self.notes.append(f"{node.name} ({node.type}): {text}")

    def is_linked(self, node: GraphNode, ident: str) -> bool:
        return (node.name, ident) in self.linked

    # -- generic mapping by identifier --------------------------------------------------------
    def generic(self, n: _Node) -> None:
        node, layout33 = n.src, self.l33[n.type]
        cur = self.lcur.get(node.type)
        shim = compat.SHIMS.get(n.type)
        inv_in = {new: old for old, new in (shim.inputs.items() if shim else ()) if new}
        inv_out = {new: old for old, new in (shim.outputs.items() if shim else ())}
        ids33 = {s.identifier: s for s in layout33.inputs}
        cur_in = {s.identifier: s for s in cur.inputs} if cur else {}
        for s in (cur.inputs if cur else ()):
            old = n.in_map.get(s.identifier) or inv_in.get(s.identifier, s.identifier)
            if old in ids33:
                n.in_map.setdefault(s.identifier, old)
        for s in (cur.outputs if cur else ()):
            old = n.out_map.get(s.identifier) or inv_out.get(s.identifier, s.identifier)
            if old in {o.identifier for o in layout33.outputs}:
                n.out_map.setdefault(s.identifier, old)
        self._generic_values(n, shim, ids33, cur_in)
        self._generic_attrs(n, shim, layout33, cur)

    def _generic_values(self, n: _Node, shim: Any, ids33: dict, cur_in: dict) -> None:
        node = n.src
        for ident, value in node.inputs.items():
            if ident in n.handled:
                continue
            old = n.in_map.get(ident)
            if old is not None:
                info33, info = ids33[old], cur_in.get(ident)
                n.inputs.setdefault(old, compat.convert_value(
                    value, info.type if info else info33.type, info33.type))
                continue
            info = cur_in.get(ident)
            expected = shim.input_init.get(ident) if shim and ident in shim.input_init \
                else (info.default if info else None)
            if expected is not None and not _same(value, expected):
                self.note(node, f"input {ident!r} = {value!r} has no Blender 3.3 form; left out")

    def _generic_attrs(self, n: _Node, shim: Any, layout33: Any, cur: Any) -> None:
        node = n.src
        inv_enum = {attr: {new: old for old, new in table.items()}
                    for attr, table in (shim.enums.items() if shim else ())}
        for name, value in node.attrs.items():
            if name in n.attrs or name in n.handled or name == "is_active_output":
                continue
            if name in layout33.properties:
                n.attrs[name] = inv_enum.get(name, {}).get(value, value)
                continue
            default = (cur.properties.get(name, {}) if cur else {}).get("default")
            if name in (shim.init if shim else {}):
                default = shim.init[name]
            if default is not None and value != default:
                self.note(node, f"attribute {name} = {value!r} has no Blender 3.3 form;"
                                " left out")

    # -- special rules (inverses of compat's conversions) -------------------------------------
    def principled(self, n: _Node) -> None:
        node, v = n.src, n.src.inputs
        for ident in ("Sheen Weight", "Sheen Tint", "Coat Weight", "Coat IOR", "Coat Tint",
                      "Subsurface Weight", "Subsurface Scale", "Specular Tint"):
            n.handled.add(ident)
        if self.is_linked(node, "Sheen Weight") or self.is_linked(node, "Sheen Tint"):
            self.note(node, "linked sheen has no exact Blender 3.3 form; left out")
        else:
            if not _same(v.get("Sheen Tint", WHITE), WHITE) and v.get("Sheen Weight", 0.0):
                self.note(node, "a sheen tint other than white has no Blender 3.3 form")
            n.inputs["Sheen"] = v.get("Sheen Weight", 0.0) / 0.2
            n.inputs["Sheen Tint"] = 0.0
        if self.is_linked(node, "Coat Weight"):
            n.in_map["Coat Weight"] = "Clearcoat"
            if not _same(v.get("Coat IOR", 1.2), 1.2):
                self.note(node, "coat IOR other than 1.2 with a linked coat weight; left out")
        else:
            n.inputs["Clearcoat"] = v.get("Coat Weight", 0.0) / 0.25
            if v.get("Coat Weight", 0.0) and not _same(v.get("Coat IOR", 1.5), 1.5):
                self.note(node, f"coat IOR {v.get('Coat IOR')!r} has no Blender 3.3 form")
        if v.get("Coat Weight", 0.0) and not _same(v.get("Coat Tint", WHITE), WHITE):
            self.note(node, "coat tint has no Blender 3.3 form; left out")
        self._subsurface_and_tint(n)

    def _subsurface_and_tint(self, n: _Node) -> None:
        node, v = n.src, n.src.inputs
        weight = v.get("Subsurface Weight", 0.0)
        if self.is_linked(node, "Subsurface Weight") or self.is_linked(node, "Subsurface Scale"):
            self.note(node, "linked subsurface weight/scale has no Blender 3.3 form; left out")
        elif weight == 0.0:
            n.inputs["Subsurface"] = 0.0
        else:
            if not _same(weight, 1.0):
                self.note(node, f"subsurface weight {weight!r} approximated by 1.0"
                                " (3.3 subsurface is a scale with full weight)")
            n.inputs["Subsurface"] = v.get("Subsurface Scale", 0.05)
            if self.is_linked(node, "Base Color"):
                self.note(node, "subsurface colour of a linked base colour left at default")
            else:
                n.inputs["Subsurface Color"] = v.get("Base Color", WHITE)
        tint = v.get("Specular Tint", WHITE)
        if self.is_linked(node, "Specular Tint") or not _same(tint, WHITE):
            self.note(node, "a coloured specular tint has no exact Blender 3.3 form; left out")
        n.inputs["Specular Tint"] = 0.0

    def noise(self, n: _Node) -> None:
        node, v, a = n.src, n.src.inputs, n.src.attrs
        lac_linked = self.is_linked(node, "Lacunarity")
        fbm = a.get("noise_type", "FBM") == "FBM" and a.get("normalize", True)
        if fbm:
            if lac_linked or not _same(v.get("Lacunarity", 2.0), 2.0):
                self.note(node, "lacunarity other than 2 on normalized fBM noise has no"
                                " Blender 3.3 form; left out")
            n.handled.update({"Lacunarity", "Offset", "Gain"})
            n.attrs["noise_dimensions"] = a.get("noise_dimensions", "3D")
            return
        n.type = "ShaderNodeTexMusgrave"
        n.handled.update({"noise_type", "noise_dimensions", "normalize"})
        n.attrs["musgrave_type"] = a.get("noise_type", "FBM")
        n.attrs["musgrave_dimensions"] = a.get("noise_dimensions", "3D")
        n.handled.update({"Roughness", "Lacunarity", "Detail", "Distortion"})
        n.in_map.update({"Vector": "Vector", "W": "W", "Scale": "Scale", "Offset": "Offset",
                         "Gain": "Gain"})
        n.out_map["Fac"] = "Fac"
        if a.get("normalize", True):
            self.note(node, "normalized multifractal noise has no Blender 3.3 form")
        rough, lac, detail = v.get("Roughness"), v.get("Lacunarity"), v.get("Detail")
        if rough is None or lac is None or detail is None:
            self.note(node, "linked roughness, lacunarity or detail has no Blender 3.3 form")
            rough = 0.5 if rough is None else rough
            lac = 2.0 if lac is None else lac
            detail = 2.0 if detail is None else detail
        if rough <= 0.0 or lac <= 1.0:
            self.note(node, "roughness <= 0 or lacunarity <= 1 cannot be a Musgrave dimension")
            dim = 0.0
        else:
            dim = -math.log(rough) / math.log(lac)
        n.inputs.update(Dimension=dim, Lacunarity=lac)
        ridged = n.attrs["musgrave_type"] in ("RIDGED_MULTIFRACTAL", "HETERO_TERRAIN")
        n.inputs["Detail"] = detail + 1.0 if (detail > 0.0 or not ridged) else 0.0
        if v.get("Distortion", 0.0) or self.is_linked(node, "Distortion"):
            self.note(node, "distortion has no Blender 3.3 Musgrave form; left out")

    def glossy(self, n: _Node) -> None:
        node = n.src
        aniso = node.inputs.get("Anisotropy", 0.0)
        if aniso == 0.0 and not any(self.is_linked(node, s) for s in
                                    ("Anisotropy", "Rotation", "Tangent")):
            n.type = "ShaderNodeBsdfGlossy"
            n.handled.update({"Anisotropy", "Rotation", "Tangent"})

    def sheen(self, n: _Node) -> None:
        node = n.src
        n.type = "ShaderNodeBsdfVelvet"
        n.in_map["Roughness"] = "Sigma"
        n.handled.add("distribution")
        if node.attrs.get("distribution") != "ASHIKHMIN":
            self.note(node, "microfiber sheen approximated by Velvet (Ashikhmin)")

    def mix(self, n: _Node) -> None:
        node, a = n.src, n.src.attrs
        if a.get("data_type") != "RGBA":
            return
        n.type = "ShaderNodeMixRGB"
        n.in_map.update({"Factor_Float": "Fac", "A_Color": "Color1", "B_Color": "Color2"})
        n.out_map["Result_Color"] = "Color"
        for ident in list(node.inputs):
            if ident not in ("Factor_Float", "A_Color", "B_Color"):
                n.handled.add(ident)
        n.attrs.update(blend_type=a.get("blend_type", "MIX"),
                       use_clamp=a.get("clamp_result", False))
        n.handled.update({"data_type", "clamp_factor", "clamp_result", "factor_mode"})
        if a.get("factor_mode", "UNIFORM") != "UNIFORM":
            self.note(node, "non-uniform mix factor has no Blender 3.3 form")

    # -- whole graph --------------------------------------------------------------------------
    def node(self, src: GraphNode) -> _Node:
        n = _Node(src=src, type=src.type)
        rule = {"ShaderNodeBsdfPrincipled": self.principled, "ShaderNodeTexNoise": self.noise,
                "ShaderNodeBsdfAnisotropic": self.glossy, "ShaderNodeBsdfSheen": self.sheen,
                "ShaderNodeMix": self.mix}.get(src.type)
        if rule is not None:
            rule(n)
        if n.type not in self.l33 and src.type != "ShaderNodeGroup":
            raise DowngradeError(f"node {src.name!r} of type {src.type} has no Blender 3.3"
                                 " equivalent")
        if src.type == "ShaderNodeGroup":
            n.inputs, n.in_map = dict(src.inputs), {k: k for k in src.inputs}
            n.in_map.update({lk.to_socket: lk.to_socket for lk in self.graph.links_into(
                src.name)})
            n.out_map = {lk.from_socket: lk.from_socket for lk in self.graph.links
                         if lk.from_node == src.name}
        else:
            self.generic(n)
        return n

    def run(self) -> Downgrade:
        rewritten = {node.name: self.node(node) for node in self.graph.nodes}
        nodes = []
        for name, n in rewritten.items():
            layout33 = self.l33.get(n.type)
            linked33 = {n.in_map.get(lk.to_socket) for lk in self.graph.links_into(name)}
            inputs = {k: v for k, v in n.inputs.items() if k not in linked33}
            if layout33 is not None:  # 3.3 order
                order = [s.identifier for s in layout33.inputs]
                inputs = {k: inputs[k] for k in order if k in inputs}
            nodes.append(GraphNode(name=name, type=n.type, inputs=inputs,
                                   outputs=n.src.outputs, attrs=n.attrs, ramp=n.src.ramp,
                                   curves=n.src.curves, group=n.src.group,
                                   label=n.src.label))
        links = []
        for lk in self.graph.links:
            src, dst = rewritten[lk.from_node], rewritten[lk.to_node]
            out_id, in_id = src.out_map.get(lk.from_socket), dst.in_map.get(lk.to_socket)
            if out_id is None or in_id is None:
                self.note(dst.src, f"link {lk.from_node}.{lk.from_socket} -> {lk.to_socket}"
                                   " has no Blender 3.3 form; left out")
                continue
            links.append(GraphLink(from_node=lk.from_node, from_socket=out_id,
                                   to_node=lk.to_node, to_socket=in_id))
        return Downgrade(MaterialGraph(nodes=nodes, links=links, blender="3.3"), self.notes)


def to_33(graph: MaterialGraph) -> Downgrade:
    """``graph`` (read in the current Blender) in Blender 3.3 terms."""
    if graph.blender == "3.3":
        return Downgrade(graph)
    return _Downgrader(graph).run()

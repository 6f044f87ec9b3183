# SPDX-License-Identifier: GPL-3.0-or-later
"""Build a parameter ranges table from a node-layout dump (``dump_node_layouts.py``).

    python materials/data/build_ranges.py materials/data/nodes-5.0.1.json \
        materials/data/ranges-5.0.1.json

For every shader node type, every input socket and node property gets an entry:

- numbers: ``[lo, hi]`` from Blender's RNA soft limits (socket subtypes: factors 0..1, colours
  0..1; node properties: soft limits within the hard ones), capped to +-1e4 as VLMaterial does;
- enums: their RNA items; booleans: ``bool``;
- ``unused`` (never a parameter): sockets whose value Blender ignores (``hide_value``: implicit
  coordinates and normals), shader sockets, the Principled ``Weight`` and the material output's
  displacement/thickness vectors (zero-width in VLMaterial's table);
- ``fixed`` (a parameter that is read but never mutated): structural enums whose change alters
  which sockets exist (``data_type``, ``factor_mode``) and Math/VectorMath ``operation``, which
  VLMaterial never samples.

RNA cannot report the per-node limits Blender's node declarations apply (the soft range of
every plain float socket is +-1e4), so a few declared ranges are taken from VLMaterial's own
``default_ranges.json`` (REFERENCE 4.4) and listed in ``DECLARED`` below.
"""

import json
import sys

LIMIT = 1e4
DECLARED = {
    "ShaderNodeTexNoise": {"Scale": [-1000.0, 1000.0], "Detail": [0.0, 15.0],
                           "Roughness": [0.0, 1.0]},
    "ShaderNodeTexMusgrave": {"Scale": [-1000.0, 1000.0], "Detail": [0.0, 15.0]},
    "ShaderNodeBsdfPrincipled": {"Subsurface IOR": [1.01, 3.8], "IOR": [0.0, 1000.0],
                                 "Emission Strength": [0.0, 1e6]},
    "ShaderNodeTexVoronoi": {"Exponent": [0.0, 32.0]},
    "ShaderNodeGamma": {"Gamma": [0.001, 10.0]},
    "ShaderNodeMixRGB": {"Fac": [0.0, 1.0]},
}
UNUSED_INPUTS = {"Weight": "internal shader weight",
                 "ShaderNodeOutputMaterial.Displacement": "zero-width in VLMaterial",
                 "ShaderNodeOutputMaterial.Thickness": "zero-width in VLMaterial"}
FIXED_ATTRS = {"data_type": "changes which sockets exist",
               "factor_mode": "changes which sockets exist",
               "operation": "never sampled (structural)",
               "target": "render engine selection", "is_active_output": "editor state"}
_KINDS = {"NodeSocketColor": "color", "NodeSocketVector": "vector", "NodeSocketInt": "int",
          "NodeSocketBool": "bool", "NodeSocketFloat": "float", "NodeSocketRotation": "vector"}


def _kind(socket_type):
    for prefix, kind in _KINDS.items():
        if socket_type.startswith(prefix):
            return kind
    return None


def _cap(lo, hi):
    return [max(float(lo), -LIMIT), min(float(hi), LIMIT)]


def _socket(node_type, sock):
    ident = sock["identifier"]
    kind = _kind(sock["type"])
    if "default" not in sock or kind is None:
        return {"unused": "no value"}
    for key in (ident, f"{node_type}.{ident}"):
        if key in UNUSED_INPUTS:
            return {"unused": UNUSED_INPUTS[key]}
    if sock.get("hide_value"):
        return {"unused": "implicit input (value ignored)"}
    if kind == "bool":
        return {"kind": "bool"}
    if kind == "color":
        return {"kind": "color", "range": [0.0, 1.0]}
    declared = DECLARED.get(node_type, {}).get(ident)
    rng = declared or _cap(sock.get("soft_min", -LIMIT), sock.get("soft_max", LIMIT))
    return {"kind": kind, "range": rng}


def _attr(name, prop):
    if name in FIXED_ATTRS:
        entry = {"fixed": FIXED_ATTRS[name]}
        if prop.get("items"):
            entry["items"] = prop["items"]
        return entry
    kind = prop.get("type")
    if kind == "ENUM":
        return {"kind": "enum", "items": prop["items"]}
    if kind == "BOOLEAN":
        return {"kind": "bool"}
    if kind in ("INT", "FLOAT"):
        lo = max(prop.get("soft_min", -LIMIT), prop.get("hard_min", -LIMIT))
        hi = min(prop.get("soft_max", LIMIT), prop.get("hard_max", LIMIT))
        rng = _cap(lo, hi)
        if kind == "INT":
            rng = [int(rng[0]), int(rng[1])]
        return {"kind": kind.lower(), "range": rng}
    return None


def build(layouts):
    """The ranges table of one layout dump."""
    nodes = {}
    for node_type, layout in sorted(layouts["nodes"].items()):
        entry = {"inputs": {s["identifier"]: _socket(node_type, s) for s in layout["inputs"]},
                 "attrs": {}}
        if node_type in ("ShaderNodeValue", "ShaderNodeRGB"):
            entry["outputs"] = {s["identifier"]: _socket(node_type, s)
                                for s in layout["outputs"]}
        for name, prop in sorted(layout["properties"].items()):
            value = _attr(name, prop)
            if value is not None:
                entry["attrs"][name] = value
        nodes[node_type] = entry
    return {"blender": layouts["blender"], "limit": LIMIT, "nodes": nodes}


def main():
    """``build_ranges.py LAYOUTS.json OUT.json``."""
    src, out = sys.argv[1], sys.argv[2]
    with open(src, encoding="utf-8") as fh:
        table = build(json.load(fh))
    with open(out, "w", encoding="utf-8") as fh:
        json.dump(table, fh, indent=1, sort_keys=True)
        fh.write("\n")


if __name__ == "__main__":
    main()

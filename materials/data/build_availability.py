# SPDX-License-Identifier: GPL-3.0-or-later
"""Build the socket-availability table: which inputs a node's modes switch off.

    .venv/bin/python materials/data/build_availability.py materials/data/ranges-5.0.1.json \
        materials/data/availability-5.0.1.json

Runs in bpy. For every shader node type of the ranges table, every combination of its enum
properties (the largest product, ShaderNodeMix's, is 152) is set on a fresh node and Blender
is asked which input sockets are ``enabled`` afterwards: the node's own update decides, so the
table is Blender's answer, not a reading of its source. A combination with every input enabled
is left out. ``materials/relevance.py`` reads the table to tell which parameters can change a
render (an unavailable socket's value is never read).
"""

import itertools
import json
import sys

import bpy


def _combos(entry):
    enums = sorted(a for a, e in entry.get("attrs", {}).items() if e.get("items"))
    items = [entry["attrs"][a]["items"] for a in enums]
    return enums, itertools.product(*items)


def _disabled(tree, node_type, enums, combo):
    node = tree.nodes.new(node_type)
    try:
        for attr, value in zip(enums, combo, strict=True):
            setattr(node, attr, value)
    except (TypeError, AttributeError):  # an item this node refuses in this Blender
        tree.nodes.remove(node)
        return None
    off = sorted(s.identifier for s in node.inputs if not s.enabled)
    tree.nodes.remove(node)
    return off


def main() -> None:
    """Write the table for the running Blender."""
    ranges, out = sys.argv[-2], sys.argv[-1]
    nodes = json.loads(open(ranges, encoding="utf-8").read())["nodes"]
    tree = bpy.data.materials.new("availability")
    tree.use_nodes = True
    tree = tree.node_tree
    table = {}
    for node_type in sorted(nodes):
        enums, combos = _combos(nodes[node_type])
        disabled = {}
        for combo in combos:
            try:
                off = _disabled(tree, node_type, enums, combo)
            except RuntimeError:  # not creatable in a material tree
                break
            if off:
                disabled["|".join(combo)] = off
        if disabled:
            table[node_type] = {"attrs": enums, "disabled": disabled}
    blender = ".".join(str(v) for v in bpy.app.version)
    with open(out, "w", encoding="utf-8") as fh:
        json.dump({"blender": blender, "nodes": table}, fh, indent=1, sort_keys=True)
        fh.write("\n")


if __name__ == "__main__":
    main()

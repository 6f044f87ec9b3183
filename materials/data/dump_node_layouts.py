# SPDX-License-Identifier: GPL-3.0-or-later
"""Write the shader-node socket layouts of the running Blender as JSON.

Run it in each Blender whose layouts matfarm needs:

    blender -b --factory-startup --python materials/data/dump_node_layouts.py -- OUT.json
    .venv/bin/python materials/data/dump_node_layouts.py OUT.json      # bpy from PyPI

The output maps every creatable shader node type to its inputs and outputs in order
(identifier, name, socket type, default value, soft range, whether the value is hidden) and
its own RNA properties (type, default, enum items, soft and hard range). ``materials/data/nodes-3.4.1.json`` (Debian's Blender
3.4.1, the 3.3 layouts) and ``materials/data/nodes-5.0.1.json`` were made with it.
"""

import json
import sys

import bpy

SKIP_PROPS = {
    "rna_type", "name", "label", "location", "width", "width_hidden", "height", "dimensions",
    "inputs", "outputs", "internal_links", "parent", "use_custom_color", "color", "select",
    "show_options", "show_preview", "hide", "mute", "show_texture", "bl_idname", "bl_label",
    "bl_description", "bl_icon", "bl_static_type", "bl_width_default", "bl_width_min",
    "bl_width_max", "bl_height_default", "bl_height_min", "bl_height_max", "type",
    "is_active_output", "color_tag", "location_absolute", "warning_propagation",
    "texture_mapping", "color_mapping", "image_user", "node_tree",
}


def _plain(value):
    if isinstance(value, (bool, int, float, str)) or value is None:
        return value
    try:
        return [_plain(v) for v in value]
    except TypeError:
        return str(value)


def _socket(sock):
    entry = {"identifier": sock.identifier, "name": sock.name, "type": sock.bl_idname}
    if hasattr(sock, "default_value"):
        entry["default"] = _plain(sock.default_value)
        prop = sock.bl_rna.properties.get("default_value")
        if prop is not None and prop.type in {"FLOAT", "INT"}:
            entry["soft_min"], entry["soft_max"] = prop.soft_min, prop.soft_max
    if getattr(sock, "hide_value", False):
        entry["hide_value"] = True  # an implicit input (coordinates, normal): value unused
    if not sock.enabled:
        entry["enabled"] = False
    return entry


def _prop(node, prop):
    entry = {"type": prop.type}
    if prop.type == "ENUM":
        entry["items"] = [item.identifier for item in prop.enum_items]
        entry["default"] = getattr(node, prop.identifier)
    elif prop.type == "POINTER":
        entry["pointer"] = prop.fixed_type.identifier
    elif prop.type in {"BOOLEAN", "INT", "FLOAT", "STRING"}:
        entry["default"] = _plain(getattr(node, prop.identifier))
        if prop.type in {"INT", "FLOAT"}:
            entry["soft_min"], entry["soft_max"] = prop.soft_min, prop.soft_max
            entry["hard_min"], entry["hard_max"] = prop.hard_min, prop.hard_max
    return entry


def _ramp(node):
    ramp = node.color_ramp
    return {
        "color_mode": ramp.color_mode,
        "interpolation": ramp.interpolation,
        "hue_interpolation": ramp.hue_interpolation,
        "elements": [[e.position, *_plain(e.color)] for e in ramp.elements],
    }


def _curves(node):
    mapping = node.mapping
    return {
        "use_clip": mapping.use_clip,
        "curves": [[_plain(p.location) for p in c.points] for c in mapping.curves],
    }


def dump():
    """Layouts of every shader node type that can be created in a material."""
    mat = bpy.data.materials.new("dump")
    mat.use_nodes = True
    tree = mat.node_tree
    names = sorted(
        t for t in dir(bpy.types)
        if t.startswith("ShaderNode") and t not in {"ShaderNodeCustomGroup", "ShaderNodeTree"}
    )
    nodes = {}
    for name in names:
        try:
            node = tree.nodes.new(name)
        except RuntimeError:
            continue
        entry = {
            "bl_idname": node.bl_idname,
            "inputs": [_socket(s) for s in node.inputs],
            "outputs": [_socket(s) for s in node.outputs],
            "properties": {
                p.identifier: _prop(node, p) for p in node.bl_rna.properties
                if p.identifier not in SKIP_PROPS and not p.is_readonly or p.type == "POINTER"
                and p.identifier in {"color_ramp", "mapping"}
            },
        }
        if hasattr(node, "color_ramp") and node.color_ramp is not None:
            entry["color_ramp"] = _ramp(node)
        if getattr(node, "mapping", None) is not None and hasattr(node.mapping, "curves"):
            entry["curve_mapping"] = _curves(node)
        nodes[name] = entry
        tree.nodes.remove(node)
    return {"blender": ".".join(str(v) for v in bpy.app.version), "nodes": nodes}


def main():
    """Write the dump to the path given as the last argument."""
    out = sys.argv[-1]
    with open(out, "w", encoding="utf-8") as fh:
        json.dump(dump(), fh, indent=1, sort_keys=True)
        fh.write("\n")


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""What a program may reach: node types, node and material fields, node properties.

Every attribute a program reads or writes goes through an allow-list here; the real datablocks
sit in underscore slots that the static policy keeps out of reach.
"""

from __future__ import annotations

import functools
import json
from pathlib import Path
from typing import Any

DENIED_NODE_TYPES = {
    "ShaderNodeScript": "script nodes run arbitrary OSL code",
    "ShaderNodeTexImage": "image textures read files",
    "ShaderNodeTexEnvironment": "environment textures read files",
    "ShaderNodeTexIES": "IES textures read files",
    "ShaderNodeTexPointDensity": "point density reads objects outside the material",
}
EXTRA_NODE_TYPES = ("NodeFrame", "NodeReroute")
ALLOWLIST_FILE = Path(__file__).parent.parent / "data" / "node-allowlist.json"
PASS_THROUGH = {"ShaderNodeGroup", "NodeFrame", "NodeReroute"}  # sockets depend on the instance
NODE_FIELDS = {"name", "label", "location", "width", "hide", "mute", "select", "show_options",
               "show_preview", "show_texture", "use_custom_color", "color"}
DENIED_NODE_PROPS = {"filepath", "bytecode", "bytecode_hash", "script", "image", "object",
                     "parent", "color_tag", "location_absolute", "warning_propagation"}
MATERIAL_FIELDS = {"blend_method", "shadow_method", "use_backface_culling",
                   "show_transparent_back", "use_screen_refraction", "refraction_depth",
                   "alpha_threshold", "pass_index", "diffuse_color", "metallic", "roughness",
                   "specular_intensity", "specular_color", "use_sss_translucency",
                   "surface_render_method", "displacement_method", "blend_shadow"}
_SIMPLE_PROP_TYPES = {"BOOLEAN", "INT", "FLOAT", "ENUM", "STRING"}


@functools.cache
def allowed_node_types() -> frozenset[str]:
    """The reviewed node types a program may create (``materials/data/node-allowlist.json``,
    built from the shipped node-layout dumps by ``build_node_allowlist.py``): a type a newer
    Blender adds is refused until it has been reviewed and the list rebuilt."""
    return frozenset(json.loads(ALLOWLIST_FILE.read_text(encoding="utf-8"))["types"])


def _node_prop(node: Any, name: str) -> Any:
    if name.startswith("_") or name in DENIED_NODE_PROPS:
        return None
    prop = node.bl_rna.properties.get(name)
    if prop is None or prop.type not in _SIMPLE_PROP_TYPES:
        return None
    return prop

# SPDX-License-Identifier: GPL-3.0-or-later
"""Read a real Blender node tree into a :class:`matfarm.materials.graph.MaterialGraph`."""

from __future__ import annotations

from typing import Any

from matfarm.materials.compat import layouts_33
from matfarm.materials.graph import CurveMap, GraphLink, GraphNode, MaterialGraph, Ramp, RampStop
from matfarm.materials.program_api import ProgramContext, program_view

# Node properties that are editor state or datablock pointers, not material parameters.
UI_PROPS = frozenset({
    "rna_type", "name", "label", "location", "location_absolute", "width", "width_hidden",
    "height", "dimensions", "inputs", "outputs", "internal_links", "parent",
    "use_custom_color", "color", "color_tag", "select", "show_options", "show_preview", "hide",
    "mute", "show_texture", "bl_idname", "bl_label", "bl_description", "bl_icon",
    "bl_static_type", "bl_width_default", "bl_width_min", "bl_width_max", "bl_height_default",
    "bl_height_min", "bl_height_max", "type", "warning_propagation", "texture_mapping",
    "color_mapping", "image_user", "node_tree", "image", "object", "script", "filepath",
    "bytecode", "bytecode_hash", "debug_zone_body_lazy_function_graph",
    "debug_zone_lazy_function_graph",
})
_SIMPLE = {"BOOLEAN", "INT", "FLOAT", "ENUM", "STRING"}


def _plain(value: Any) -> Any:
    if isinstance(value, (bool, int, float, str)):
        return value
    return [float(v) for v in value]


def _attrs(node: Any) -> dict[str, Any]:
    out = {}
    for prop in node.bl_rna.properties:
        if prop.identifier in UI_PROPS or prop.type not in _SIMPLE or prop.is_readonly:
            continue
        if prop.type == "ENUM" and prop.is_enum_flag:
            continue
        out[prop.identifier] = _plain(getattr(node, prop.identifier))
    return out


def _ramp(node: Any) -> Ramp | None:
    ramp = getattr(node, "color_ramp", None)
    if ramp is None:
        return None
    return Ramp(color_mode=ramp.color_mode, interpolation=ramp.interpolation,
                hue_interpolation=ramp.hue_interpolation,
                stops=[RampStop(position=float(e.position), color=_plain(e.color))
                       for e in ramp.elements])


def _curves(node: Any) -> CurveMap | None:
    mapping = getattr(node, "mapping", None)
    if mapping is None or not hasattr(mapping, "curves"):
        return None
    return CurveMap(use_clip=bool(mapping.use_clip),
                    curves=[[_plain(p.location) for p in c.points] for c in mapping.curves])


def _node(node: Any) -> GraphNode:
    inputs = {s.identifier: _plain(s.default_value) for s in node.inputs
              if not s.is_linked and hasattr(s, "default_value")}
    outputs = {}
    if node.bl_idname in ("ShaderNodeValue", "ShaderNodeRGB"):
        outputs = {s.identifier: _plain(s.default_value) for s in node.outputs}
    group = getattr(node, "node_tree", None)
    return GraphNode(name=node.name, type=node.bl_idname, inputs=inputs, outputs=outputs,
                     attrs=_attrs(node), ramp=_ramp(node), curves=_curves(node),
                     group=group.name if group is not None else None, label=node.label)


def describe_tree(bpy: Any, tree: Any) -> MaterialGraph:
    """The graph of ``tree``; links in node order, then input-socket order."""
    nodes = [_node(n) for n in tree.nodes]
    index = {n.name: i for i, n in enumerate(tree.nodes)}
    links = []
    for lk in tree.links:
        if lk.is_muted:  # invalid (cyclic) links are kept: Blender still renders with them
            continue
        to_pos = list(lk.to_node.inputs).index(lk.to_socket)
        links.append(((index[lk.to_node.name], to_pos), GraphLink(
            from_node=lk.from_node.name, from_socket=lk.from_socket.identifier,
            to_node=lk.to_node.name, to_socket=lk.to_socket.identifier)))
    links.sort(key=lambda x: x[0])
    version = ".".join(str(v) for v in bpy.app.version)
    return MaterialGraph(nodes=nodes, links=[lk for _, lk in links], blender=version)


def describe_program(bpy: Any, ctx: ProgramContext) -> MaterialGraph:
    """The graph as the program wrote it (3.3 node types, identifiers and values in the 3.3
    dialect), read before the deferred conversions; nodes the conversions add are not in it."""
    views = program_view(ctx)
    by_name = {v.real.name: v for v in views}
    nodes = []
    for v in views:
        real = _node(v.real)
        nodes.append(GraphNode(name=real.name, type=v.type, inputs=v.inputs,
                               outputs=real.outputs,
                               attrs=real.attrs if v.attrs is None else v.attrs,
                               ramp=real.ramp, curves=real.curves, group=real.group,
                               label=real.label))
    pending = []
    for lk in ctx.tree.links:
        src, dst = by_name.get(lk.from_node.name), by_name.get(lk.to_node.name)
        if src is None or dst is None or lk.is_muted:
            continue
        out_id = src.output_ids.get(lk.from_socket.identifier)
        in_id = dst.input_ids.get(lk.to_socket.identifier)
        if out_id is not None and in_id is not None:
            pending.append((lk.from_node.name, out_id, dst, in_id))
    for v in views:
        for socket, in_id in v.held_links:
            src = by_name.get(socket.node.name)
            out_id = src.output_ids.get(socket.identifier) if src is not None else None
            if out_id is not None:
                pending.append((socket.node.name, out_id, v, in_id))
    order = {v.real.name: i for i, v in enumerate(views)}
    links = []
    for from_node, out_id, dst, in_id in pending:
        layout = layouts_33().get(dst.type) if dst.attrs is not None else None
        ids = [s.identifier for s in (layout.inputs if layout else dst.real.inputs)]
        pos = ids.index(in_id) if in_id in ids else len(ids)
        links.append(((order[dst.real.name], pos), GraphLink(
            from_node=from_node, from_socket=out_id, to_node=dst.real.name, to_socket=in_id)))
    links.sort(key=lambda x: x[0])
    return MaterialGraph(nodes=nodes, links=[lk for _, lk in links],
                         blender="3.3" if ctx.dialect == "3.3" else
                         ".".join(str(v) for v in bpy.app.version))

# SPDX-License-Identifier: GPL-3.0-or-later
"""What a material program touches: proxies over its own material, never real bpy objects.

The program gets a ``material`` proxy and, for ``import bpy``, a module proxy that offers only
``bpy.types`` (for annotations) and ``bpy.data.node_groups`` (loaded from the configured
node-group library). Every attribute a program reads or writes goes through an allow-list here;
the real datablocks sit in underscore slots that the static policy keeps out of reach.

In the ``3.3`` dialect the proxies also apply :mod:`matfarm.materials.compat`: socket indices
are resolved in 3.3 layouts, removed node types are replaced, 3.3 defaults are materialised and
deferred conversions run in :func:`finalize`. In the ``5.0`` dialect indices and types pass
through to the running Blender unchanged. Either way names and identifiers work.
"""

from __future__ import annotations

import functools
import json
import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from matfarm.materials import compat
from matfarm.materials.sandbox import PolicyViolation, ProgramLimitError, SafeMath

DIALECTS = ("3.3", "5.0")
DENIED_NODE_TYPES = {
    "ShaderNodeScript": "script nodes run arbitrary OSL code",
    "ShaderNodeTexImage": "image textures read files",
    "ShaderNodeTexEnvironment": "environment textures read files",
    "ShaderNodeTexIES": "IES textures read files",
    "ShaderNodeTexPointDensity": "point density reads objects outside the material",
}
EXTRA_NODE_TYPES = ("NodeFrame", "NodeReroute")
ALLOWLIST_FILE = Path(__file__).parent / "data" / "node-allowlist.json"


@functools.cache
def allowed_node_types() -> frozenset[str]:
    """The reviewed node types a program may create (``materials/data/node-allowlist.json``,
    built from the shipped node-layout dumps by ``build_node_allowlist.py``): a type a newer
    Blender adds is refused until it has been reviewed and the list rebuilt."""
    return frozenset(json.loads(ALLOWLIST_FILE.read_text(encoding="utf-8"))["types"])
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
_BLEND_TO_RENDER_METHOD = {"BLEND": "BLENDED", "OPAQUE": "DITHERED", "CLIP": "DITHERED",
                           "HASHED": "DITHERED"}
_SIMPLE_PROP_TYPES = {"BOOLEAN", "INT", "FLOAT", "ENUM", "STRING"}


def _plain(value: Any) -> Any:
    if isinstance(value, (bool, int, float, str)) or value is None:
        return value
    try:
        return [_plain(v) for v in value]
    except TypeError:
        return str(value)


class ProgramContext:
    """Everything one program run shares: the real tree, the dialect, limits and notes."""

    def __init__(self, material: Any, dialect: str = "3.3",
                 group_loader: Callable[[str], Any] | None = None,
                 max_nodes: int = 256, max_links: int = 1024) -> None:
        if dialect not in DIALECTS:
            raise ValueError(f"dialect must be one of {DIALECTS}, got {dialect!r}")
        self.material = material
        self.tree = material.node_tree
        self.dialect = dialect
        self.group_loader = group_loader
        self.max_nodes = max_nodes
        self.max_links = max_links
        self.notes: list[str] = []
        self.nodes: list[NodeProxy] = []
        self.links_made = 0
        self.groups_used: list[str] = []

    def note(self, text: str) -> None:
        """Record one rewrite (kept once, in order)."""
        if text and text not in self.notes:
            self.notes.append(text)

    def proxy_for(self, real_node: Any) -> NodeProxy:
        """The proxy of a real node of this tree (a pass-through proxy for strangers)."""
        for p in self.nodes:
            if p._node == real_node:
                return p
        return NodeProxy(self, real_node, None)


def make_environment(ctx: ProgramContext) -> tuple[MaterialProxy, dict[str, Any]]:
    """The ``material`` argument and the importable modules for one program run."""
    return MaterialProxy(ctx), {"bpy": BpyProxy(ctx), "math": SafeMath()}


def finalize(ctx: ProgramContext) -> None:
    """Run the deferred 3.3 conversions once the program has built its tree."""
    for proxy in list(ctx.nodes):
        shim = proxy._shim
        if shim is None or not proxy._alive():
            continue
        if shim.finalize is not None:
            shim.finalize(_Finalizer(ctx, proxy))


@dataclass(frozen=True)
class ProgramNode:
    """One node as the program wrote it (3.3 terms in the 3.3 dialect), read before finalize."""

    real: Any
    """The real node it became."""
    type: str
    """The node type the program asked for."""
    inputs: dict[str, Any]
    """Unlinked input values by (3.3) identifier."""
    attrs: dict[str, Any] | None
    """(3.3) attribute values, ``None`` when the real node's attributes are the program's."""
    input_ids: dict[str, str]
    """Real input identifier -> program-level identifier."""
    output_ids: dict[str, str]
    """Real output identifier -> program-level identifier."""
    held_links: tuple[tuple[Any, str], ...]
    """Links into deferred inputs: (real source socket, program-level input identifier)."""


def program_view(ctx: ProgramContext) -> list[ProgramNode]:
    """The program's own nodes in the terms it used; call it before :func:`finalize`."""
    out = []
    for proxy in ctx.nodes:
        if not proxy._alive():
            continue
        node, shim, layout = proxy._node, proxy._shim, proxy._layout
        if shim is None:
            ids_in = {s.identifier: s.identifier for s in node.inputs}
            ids_out = {s.identifier: s.identifier for s in node.outputs}
            inputs = {s.identifier: _plain(s.default_value) for s in node.inputs
                      if not s.is_linked and hasattr(s, "default_value")}
            out.append(ProgramNode(node, proxy._requested, inputs, None, ids_in, ids_out, ()))
            continue
        inputs, ids_in, held = {}, {}, []
        for info in layout.inputs:
            if info.identifier in proxy._deferred:
                d = proxy._deferred[info.identifier]
                if d._link is not None:
                    held.append((d._link, info.identifier))
                else:
                    inputs[info.identifier] = d._value
                continue
            new_id = shim.inputs.get(info.identifier, info.identifier)
            real = _find_socket(node.inputs, new_id) if new_id else None
            if real is None:
                if info.default is not None:
                    inputs[info.identifier] = proxy._dropped.get(info.identifier, info.default)
                continue
            ids_in[real.identifier] = info.identifier
            if not real.is_linked and hasattr(real, "default_value") and info.default is not None:
                inputs[info.identifier] = compat.convert_value(
                    _plain(real.default_value), real.bl_idname, info.type)
        ids_out = {}
        for info in layout.outputs:
            new_id = shim.outputs.get(info.identifier, info.identifier)
            real = _find_socket(node.outputs, new_id)
            if real is not None:
                ids_out[real.identifier] = info.identifier
        out.append(ProgramNode(node, proxy._requested, inputs, dict(proxy._attrs33), ids_in,
                               ids_out, tuple(held)))
    return out


class _Opaque:
    """Proxies print as their kind only (no memory addresses reach a program)."""

    __slots__ = ()

    def __repr__(self) -> str:
        return f"<{type(self).__name__}>"

    __str__ = __repr__


class _Stub:
    __slots__ = ("_name",)

    def __init__(self, name: str) -> None:
        self._name = name

    def __getattr__(self, name: str) -> _Stub:
        if name.startswith("_"):
            raise AttributeError(name)
        return _Stub(f"{self._name}.{name}")

    def __repr__(self) -> str:
        return f"<bpy.types.{self._name}>"


class BpyProxy(_Opaque):
    """``import bpy`` inside a program: ``bpy.types`` for annotations, ``bpy.data.node_groups``."""

    __slots__ = ("_ctx", "types", "data")

    def __init__(self, ctx: ProgramContext) -> None:
        object.__setattr__(self, "_ctx", ctx)
        object.__setattr__(self, "types", _Stub("types"))
        object.__setattr__(self, "data", DataProxy(ctx))

    def __getattr__(self, name: str) -> Any:
        raise PolicyViolation(f"bpy.{name} is not available to material programs")

    def __setattr__(self, name: str, value: Any) -> None:
        raise PolicyViolation("the bpy module is read-only for material programs")


class DataProxy(_Opaque):
    """``bpy.data`` inside a program: only ``node_groups``."""

    __slots__ = ("_ctx", "node_groups")

    def __init__(self, ctx: ProgramContext) -> None:
        object.__setattr__(self, "_ctx", ctx)
        object.__setattr__(self, "node_groups", NodeGroupsProxy(ctx))

    def __getattr__(self, name: str) -> Any:
        raise PolicyViolation(f"bpy.data.{name} is not available to material programs")

    def __setattr__(self, name: str, value: Any) -> None:
        raise PolicyViolation("bpy.data is read-only for material programs")


class NodeGroupsProxy(_Opaque):
    """``bpy.data.node_groups[name]``: groups come from the node-group library, by name."""

    __slots__ = ("_ctx",)

    def __init__(self, ctx: ProgramContext) -> None:
        self._ctx = ctx

    def __getitem__(self, name: str) -> GroupRef:
        group = self.get(name)
        if group is None:
            raise KeyError(f"node group '{name}' is not in the node-group library")
        return group

    def get(self, name: str, default: Any = None) -> GroupRef | None:
        """The group called ``name`` or ``default``."""
        if not isinstance(name, str):
            raise TypeError("node group names are strings")
        if self._ctx.group_loader is None:
            return default
        real = self._ctx.group_loader(name)
        if real is None:
            return default
        if name not in self._ctx.groups_used:
            self._ctx.groups_used.append(name)
        return GroupRef(real)

    def __contains__(self, name: str) -> bool:
        return self.get(name) is not None


class GroupRef:
    """An opaque handle of a library node group, assignable to ``group_node.node_tree``."""

    __slots__ = ("_group",)

    def __init__(self, group: Any) -> None:
        self._group = group

    @property
    def name(self) -> str:
        """The group's name."""
        return self._group.name

    def __repr__(self) -> str:
        return f"<node group {self._group.name!r}>"


class MaterialProxy(_Opaque):
    """The ``material`` a program receives."""

    __slots__ = ("_ctx", "_tree")

    def __init__(self, ctx: ProgramContext) -> None:
        object.__setattr__(self, "_ctx", ctx)
        object.__setattr__(self, "_tree", TreeProxy(ctx))

    @property
    def use_nodes(self) -> bool:
        """Always True: a material program's material always has a node tree."""
        return True

    @property
    def node_tree(self) -> TreeProxy:
        """The material's node tree."""
        return self._tree

    @property
    def name(self) -> str:
        """The material's name."""
        return self._ctx.material.name

    def __getattr__(self, name: str) -> Any:
        if name in MATERIAL_FIELDS and hasattr(self._ctx.material, name):
            return _plain(getattr(self._ctx.material, name))
        raise PolicyViolation(f"material.{name} is not available to material programs")

    def __setattr__(self, name: str, value: Any) -> None:
        mat = self._ctx.material
        if name == "use_nodes":
            return
        if name not in MATERIAL_FIELDS:
            raise PolicyViolation(f"material.{name} cannot be set by material programs")
        if hasattr(mat, name):
            setattr(mat, name, value)
        elif name == "blend_method" and hasattr(mat, "surface_render_method"):
            mat.surface_render_method = _BLEND_TO_RENDER_METHOD.get(value, "DITHERED")
            self._ctx.note("material.blend_method -> surface_render_method (Blender 4.2)")
        else:
            self._ctx.note(f"material.{name} ignored (not in this Blender)")


class TreeProxy(_Opaque):
    """``material.node_tree``."""

    __slots__ = ("_ctx", "nodes", "links")

    def __init__(self, ctx: ProgramContext) -> None:
        object.__setattr__(self, "_ctx", ctx)
        object.__setattr__(self, "nodes", NodesProxy(ctx))
        object.__setattr__(self, "links", LinksProxy(ctx))

    @property
    def name(self) -> str:
        """The tree's name."""
        return self._ctx.tree.name

    def __getattr__(self, name: str) -> Any:
        raise PolicyViolation(f"node_tree.{name} is not available to material programs")

    def __setattr__(self, name: str, value: Any) -> None:
        raise PolicyViolation("node_tree attributes cannot be set by material programs")


class NodesProxy(_Opaque):
    """``node_tree.nodes``: create, find and remove the program's own nodes."""

    __slots__ = ("_ctx",)

    def __init__(self, ctx: ProgramContext) -> None:
        self._ctx = ctx

    def new(self, type: str) -> NodeProxy:  # noqa: A002 - bpy's own parameter name
        """Create a node of ``type`` (a bl_idname), mapped to this Blender in the 3.3 dialect."""
        ctx = self._ctx
        if not isinstance(type, str):
            raise TypeError("nodes.new() takes a node type name")
        if type in DENIED_NODE_TYPES:
            raise PolicyViolation(f"node type {type} is not allowed: {DENIED_NODE_TYPES[type]}")
        if not (type.startswith("ShaderNode") or type in EXTRA_NODE_TYPES):
            raise RuntimeError(f"Node type {type} undefined")
        if type not in allowed_node_types():
            raise PolicyViolation(f"node type {type} is not on the reviewed allow-list of node"
                                  " types (materials/data/node-allowlist.json)")
        if len(ctx.tree.nodes) >= ctx.max_nodes:
            raise ProgramLimitError(f"node limit of {ctx.max_nodes} nodes reached")
        shim = None
        if ctx.dialect == "3.3" and type in compat.layouts_33() and type not in PASS_THROUGH:
            shim = compat.shim_for(type)
        real = ctx.tree.nodes.new(shim.new_type if shim else type)
        proxy = NodeProxy(ctx, real, shim, requested=type)
        ctx.nodes.append(proxy)
        if shim is not None:
            proxy._materialise_33()
        return proxy

    def remove(self, node: NodeProxy) -> None:
        """Remove one of the program's nodes."""
        if not isinstance(node, NodeProxy):
            raise TypeError("nodes.remove() takes a node")
        self._ctx.tree.nodes.remove(node._node)
        self._ctx.nodes = [p for p in self._ctx.nodes if p is not node]

    def clear(self) -> None:
        """Remove every node."""
        self._ctx.tree.nodes.clear()
        self._ctx.nodes = []

    def get(self, key: str, default: Any = None) -> NodeProxy | None:
        """The node named ``key`` or ``default``."""
        real = self._ctx.tree.nodes.get(key)
        return default if real is None else self._ctx.proxy_for(real)

    def __getitem__(self, key: int | str) -> NodeProxy:
        return self._ctx.proxy_for(self._ctx.tree.nodes[key])

    def __len__(self) -> int:
        return len(self._ctx.tree.nodes)

    def __iter__(self) -> Iterator[NodeProxy]:
        return iter([self._ctx.proxy_for(n) for n in self._ctx.tree.nodes])

    def __contains__(self, key: str) -> bool:
        return self._ctx.tree.nodes.get(key) is not None


class LinksProxy(_Opaque):
    """``node_tree.links``."""

    __slots__ = ("_ctx",)

    def __init__(self, ctx: ProgramContext) -> None:
        self._ctx = ctx

    def new(self, input: Any, output: Any, verify_limits: bool = True) -> LinkProxy:  # noqa: A002
        """Link an output socket to an input socket (either order, as bpy accepts)."""
        ctx = self._ctx
        a, b = input, output
        for s in (a, b):
            if not isinstance(s, (SocketProxy, DeferredSocket, DroppedSocket)):
                raise TypeError("links.new() takes two sockets")
        if a._is_input() and not b._is_input():
            a, b = b, a
        if a._is_input() or not b._is_input():
            raise RuntimeError("links.new() needs one output and one input socket")
        ctx.links_made += 1
        if ctx.links_made > ctx.max_links:
            raise ProgramLimitError(f"link limit of {ctx.max_links} links reached")
        if isinstance(a, DroppedSocket):
            ctx.note(f"link from removed output {a._label} dropped")
            return LinkProxy(ctx, None, a, b)
        if isinstance(b, DroppedSocket):
            ctx.note(f"link into removed input {b._label} dropped")
            return LinkProxy(ctx, None, a, b)
        if isinstance(b, DeferredSocket):
            b._link = a._real
            return LinkProxy(ctx, None, a, b)
        real = ctx.tree.links.new(a._real, b._real)
        return LinkProxy(ctx, real, a, b)

    def remove(self, link: LinkProxy) -> None:
        """Remove a link made by the program."""
        if not isinstance(link, LinkProxy):
            raise TypeError("links.remove() takes a link")
        if isinstance(link._to, DeferredSocket):
            link._to._link = None
        elif link._real is not None:
            self._ctx.tree.links.remove(link._real)

    def clear(self) -> None:
        """Remove every link."""
        self._ctx.tree.links.clear()
        for p in self._ctx.nodes:
            for d in p._deferred.values():
                d._link = None

    def __len__(self) -> int:
        return len(self._ctx.tree.links)

    def __iter__(self) -> Iterator[LinkProxy]:
        ctx = self._ctx
        return iter([LinkProxy(ctx, lk, None, None) for lk in ctx.tree.links])


class LinkProxy(_Opaque):
    """A link, as ``links.new`` returns it."""

    __slots__ = ("_ctx", "_real", "_from", "_to")

    def __init__(self, ctx: ProgramContext, real: Any, frm: Any, to: Any) -> None:
        self._ctx, self._real, self._from, self._to = ctx, real, frm, to

    @property
    def is_valid(self) -> bool:
        """Whether Blender considers the link valid."""
        return True if self._real is None else bool(self._real.is_valid)

    @property
    def from_node(self) -> NodeProxy | None:
        """The node the link starts at."""
        return self._ctx.proxy_for(self._real.from_node) if self._real is not None else None

    @property
    def to_node(self) -> NodeProxy | None:
        """The node the link ends at."""
        return self._ctx.proxy_for(self._real.to_node) if self._real is not None else None

    @property
    def from_socket(self) -> Any:
        """The output socket."""
        return self._from

    @property
    def to_socket(self) -> Any:
        """The input socket."""
        return self._to


class NodeProxy:
    """A node the program created (or found in its own tree)."""

    __slots__ = ("_ctx", "_node", "_shim", "_layout", "_deferred", "_attrs33", "_requested",
                 "_touched", "_dropped")

    def __init__(self, ctx: ProgramContext, node: Any, shim: compat.NodeShim | None,
                 requested: str | None = None) -> None:
        object.__setattr__(self, "_ctx", ctx)
        object.__setattr__(self, "_node", node)
        object.__setattr__(self, "_shim", shim)
        layout = compat.layouts_33().get(shim.old_type) if shim else None
        object.__setattr__(self, "_layout", layout)
        object.__setattr__(self, "_deferred", {})
        object.__setattr__(self, "_attrs33", {})
        object.__setattr__(self, "_requested", requested or node.bl_idname)
        object.__setattr__(self, "_touched", set())
        object.__setattr__(self, "_dropped", {})

    # -- 3.3 set-up -------------------------------------------------------------------------
    def _materialise_33(self) -> None:
        shim, layout, node = self._shim, self._layout, self._node
        for info in layout.inputs:
            if info.identifier in shim.deferred:
                self._deferred[info.identifier] = DeferredSocket(self, info)
                continue
            new_id = shim.inputs.get(info.identifier, info.identifier)
            real = _find_socket(node.inputs, new_id) if new_id else None
            if real is not None and info.default is not None and hasattr(real, "default_value"):
                _try_set(real, compat.convert_value(info.default, info.type, real.bl_idname))
        for name, meta in layout.properties.items():
            if meta.get("type") in _SIMPLE_PROP_TYPES and "default" in meta:
                self._attrs33[name] = meta["default"]
                new_name = shim.attrs.get(name, name)
                if hasattr(node, new_name):
                    _try_setattr(node, new_name, compat.map_enum(shim, name, meta["default"]))
        for name, value in shim.init.items():
            setattr(node, name, value)
        for ident, value in shim.input_init.items():
            real = _find_socket(node.inputs, ident)
            if real is not None:
                real.default_value = value
        if shim.note:
            self._ctx.note(shim.note)

    def _alive(self) -> bool:
        try:
            return self._node.name in self._ctx.tree.nodes
        except ReferenceError:
            return False

    # -- sockets ----------------------------------------------------------------------------
    @property
    def inputs(self) -> SocketsProxy:
        """The node's input sockets (3.3 layout in the 3.3 dialect)."""
        return SocketsProxy(self, is_input=True)

    @property
    def outputs(self) -> SocketsProxy:
        """The node's output sockets (3.3 layout in the 3.3 dialect)."""
        return SocketsProxy(self, is_input=False)

    def _socket(self, key: int | str, is_input: bool) -> Any:
        real_list = self._node.inputs if is_input else self._node.outputs
        layout = self._layout
        if layout is None:
            if isinstance(key, str):
                real = _find_socket(real_list, key, by_name=True)
                if real is None:
                    raise KeyError(f"bpy_prop_collection[key]: key \"{key}\" not found")
                return SocketProxy(self, real, None)
            return SocketProxy(self, real_list[key], None)
        infos = layout.inputs if is_input else layout.outputs
        if isinstance(key, int):
            if not -len(infos) <= key < len(infos):
                raise IndexError(f"bpy_prop_collection[index]: index {key} out of range"
                                 f" ({self._requested} has {len(infos)}"
                                 f" {'inputs' if is_input else 'outputs'} in Blender 3.3)")
            info = infos[key]
        else:
            info = layout.input_by_key(key) if is_input else layout.output_by_key(key)
            if info is None:
                real = _find_socket(real_list, key, by_name=True)
                if real is None:
                    raise KeyError(f"bpy_prop_collection[key]: key \"{key}\" not found")
                self._touched.add(real.identifier)  # addressed in current terms: keep as set
                return SocketProxy(self, real, None)
        if is_input and info.identifier in self._deferred:
            return self._deferred[info.identifier]
        table = self._shim.inputs if is_input else self._shim.outputs
        new_id = table.get(info.identifier, info.identifier)
        real = _find_socket(real_list, new_id) if new_id else None
        kind = "inputs" if is_input else "outputs"
        if real is None:
            return DroppedSocket(self, info, is_input)
        if isinstance(key, int) and list(real_list).index(real) != key % len(infos):
            self._ctx.note(f"{self._requested}.{kind}[{key}] -> '{real.identifier}'"
                           " (3.3 socket index)")
        return SocketProxy(self, real, info)

    # -- attributes -------------------------------------------------------------------------
    @property
    def color_ramp(self) -> ColorRampProxy:
        """The node's colour ramp (ShaderNodeValToRGB)."""
        ramp = getattr(self._node, "color_ramp", None)
        if ramp is None:
            raise AttributeError(f"'{self._requested}' object has no attribute 'color_ramp'")
        return ColorRampProxy(ramp)

    @property
    def mapping(self) -> CurveMappingProxy:
        """The node's curve mapping (RGB, Vector and Float Curve nodes)."""
        mapping = getattr(self._node, "mapping", None)
        if mapping is None or not hasattr(mapping, "curves"):
            raise AttributeError(f"'{self._requested}' object has no attribute 'mapping'")
        return CurveMappingProxy(mapping)

    @property
    def node_tree(self) -> GroupRef | None:
        """The group of a group node."""
        tree = getattr(self._node, "node_tree", None)
        return GroupRef(tree) if tree is not None else None

    @property
    def bl_idname(self) -> str:
        """The node type as the program asked for it."""
        return self._requested

    def __getattr__(self, name: str) -> Any:
        node = self._node
        if name in NODE_FIELDS and name not in self._renamed():
            return _plain(getattr(node, name))
        if name in self._attrs33:
            return self._attrs33[name]
        prop = _node_prop(node, self._map_attr(name))
        if prop is None:
            raise AttributeError(f"'{self._requested}' object has no attribute '{name}'")
        return _plain(getattr(node, prop.identifier))

    def __setattr__(self, name: str, value: Any) -> None:
        node = self._node
        if name == "node_tree":
            self._set_group(value)
            return
        if name in NODE_FIELDS and name not in self._renamed():
            setattr(node, name, value)
            return
        if name in self._attrs33:
            self._attrs33[name] = value
            value = compat.map_enum(self._shim, name, value)
        prop = _node_prop(node, self._map_attr(name))
        if prop is None:
            if name in self._attrs33:
                return  # a 3.3 attribute this Blender no longer has: kept for finalize only
            raise AttributeError(f"'{self._requested}' object has no attribute '{name}'")
        if prop.is_readonly:
            raise AttributeError(f"bpy_struct: attribute \"{name}\" from"
                                 f" \"{self._requested}\" is read-only")
        setattr(node, prop.identifier, value)

    def _map_attr(self, name: str) -> str:
        return self._shim.attrs.get(name, name) if self._shim else name

    def _renamed(self) -> Mapping[str, str]:
        """3.3 attributes with a new name (a 3.3 node attribute may shadow a Node field)."""
        return self._shim.attrs if self._shim else {}

    def _set_group(self, value: Any) -> None:
        if not isinstance(value, GroupRef):
            raise TypeError("node_tree must be a node group from bpy.data.node_groups")
        if not hasattr(self._node, "node_tree"):
            raise AttributeError(f"'{self._requested}' object has no attribute 'node_tree'")
        self._node.node_tree = value._group

    def __repr__(self) -> str:
        return f"<{self._requested} {self._node.name!r}>"


def _node_prop(node: Any, name: str) -> Any:
    if name.startswith("_") or name in DENIED_NODE_PROPS:
        return None
    prop = node.bl_rna.properties.get(name)
    if prop is None or prop.type not in _SIMPLE_PROP_TYPES:
        return None
    return prop


def _find_socket(sockets: Any, key: str, by_name: bool = False) -> Any:
    for s in sockets:
        if s.identifier == key:
            return s
    if by_name:  # like bpy: among same-named sockets (Mix A/B...), the available one wins
        named = [s for s in sockets if s.name == key]
        return next((s for s in named if s.enabled), named[0] if named else None)
    return None


def _try_set(socket: Any, value: Any) -> None:
    try:
        socket.default_value = value
    except (TypeError, ValueError, AttributeError):
        pass


def _try_setattr(obj: Any, name: str, value: Any) -> None:
    try:
        setattr(obj, name, value)
    except (TypeError, ValueError, AttributeError):
        pass


class SocketsProxy(_Opaque):
    """``node.inputs`` / ``node.outputs``."""

    __slots__ = ("_owner", "_is_input")

    def __init__(self, owner: NodeProxy, is_input: bool) -> None:
        self._owner, self._is_input = owner, is_input

    def __getitem__(self, key: int | str) -> Any:
        if not isinstance(key, (int, str)) or isinstance(key, bool):
            raise TypeError("sockets are indexed by int or str")
        return self._owner._socket(key, self._is_input)

    def get(self, key: str, default: Any = None) -> Any:
        """The socket called ``key`` or ``default``."""
        try:
            return self[key]
        except (KeyError, IndexError):
            return default

    def __len__(self) -> int:
        layout = self._owner._layout
        if layout is not None:
            return len(layout.inputs if self._is_input else layout.outputs)
        real = self._owner._node.inputs if self._is_input else self._owner._node.outputs
        return len(real)

    def __iter__(self) -> Iterator[Any]:
        return iter([self[i] for i in range(len(self))])


class SocketProxy:
    """One real socket of a program's node."""

    __slots__ = ("_owner", "_real", "_info")

    def __init__(self, owner: NodeProxy, real: Any, info: compat.SocketInfo | None) -> None:
        self._owner, self._real, self._info = owner, real, info

    def _is_input(self) -> bool:
        return not self._real.is_output

    @property
    def default_value(self) -> Any:
        """The socket's value (lists for vectors and colours)."""
        if not hasattr(self._real, "default_value"):
            raise AttributeError(f"'{self._real.bl_idname}' object has no attribute"
                                 " 'default_value'")
        value = _plain(self._real.default_value)
        return ArrayValue(self, value) if isinstance(value, list) else value

    @default_value.setter
    def default_value(self, value: Any) -> None:
        if isinstance(value, ArrayValue):
            value = list(value)
        if not hasattr(self._real, "default_value"):
            raise AttributeError(f"'{self._real.bl_idname}' object has no attribute"
                                 " 'default_value'")
        if self._info is not None:
            value = compat.convert_value(value, self._info.type, self._real.bl_idname)
        self._real.default_value = value

    @property
    def name(self) -> str:
        """Socket name (of the 3.3 layout in the 3.3 dialect)."""
        return self._info.name if self._info else self._real.name

    @property
    def identifier(self) -> str:
        """Socket identifier."""
        return self._real.identifier

    @property
    def is_linked(self) -> bool:
        """Whether a link ends or starts here."""
        return bool(self._real.is_linked)

    @property
    def enabled(self) -> bool:
        """Whether the socket is enabled."""
        return bool(self._real.enabled)

    @property
    def type(self) -> str:
        """Socket data type (VALUE, RGBA, VECTOR, SHADER...)."""
        return self._real.type

    @property
    def node(self) -> NodeProxy:
        """The node the socket belongs to."""
        return self._owner

    @property
    def hide(self) -> bool:
        """Whether the socket is hidden in the editor."""
        return bool(self._real.hide)

    @hide.setter
    def hide(self, value: bool) -> None:
        self._real.hide = bool(value)

    def __repr__(self) -> str:
        return f"<socket {self._real.identifier!r}>"


class DeferredSocket(_Opaque):
    """A 3.3 input whose value and link are converted after the program (see compat)."""

    __slots__ = ("_owner", "_info", "_value", "_link")

    def __init__(self, owner: NodeProxy, info: compat.SocketInfo) -> None:
        self._owner, self._info = owner, info
        self._value, self._link = info.default, None

    def _is_input(self) -> bool:
        return True

    @property
    def default_value(self) -> Any:
        """The 3.3 value as the program set it."""
        return ArrayValue(self, list(self._value)) if isinstance(self._value, list) \
            else self._value

    @default_value.setter
    def default_value(self, value: Any) -> None:
        value = list(value) if isinstance(value, (list, tuple, ArrayValue)) else value
        expect_list = isinstance(self._info.default, list)
        if expect_list != isinstance(value, list) or (
                expect_list and len(value) != len(self._info.default)):
            raise ValueError(f"{self._info.name}: expected"
                             f" {len(self._info.default) if expect_list else 'a single'} value(s)")
        self._value = [float(v) for v in value] if expect_list else float(value)

    @property
    def name(self) -> str:
        """The 3.3 socket name."""
        return self._info.name

    @property
    def identifier(self) -> str:
        """The 3.3 socket identifier."""
        return self._info.identifier

    @property
    def is_linked(self) -> bool:
        """Whether the program linked something into it."""
        return self._link is not None

    @property
    def node(self) -> NodeProxy:
        """The node the socket belongs to."""
        return self._owner


class DroppedSocket(_Opaque):
    """A 3.3 socket with no counterpart in this Blender: values and links are dropped."""

    __slots__ = ("_owner", "_info", "_input", "_label")

    def __init__(self, owner: NodeProxy, info: compat.SocketInfo, is_input: bool) -> None:
        self._owner, self._info, self._input = owner, info, is_input
        self._label = f"{owner._requested}.{info.identifier}"

    def _is_input(self) -> bool:
        return self._input

    @property
    def default_value(self) -> Any:
        """The 3.3 default value."""
        return self._info.default

    @default_value.setter
    def default_value(self, value: Any) -> None:
        if self._input:  # kept for the program-level record (program_view)
            self._owner._dropped[self._info.identifier] = _plain(value)
        self._owner._ctx.note(f"value for removed socket {self._label} dropped")

    @property
    def name(self) -> str:
        """The 3.3 socket name."""
        return self._info.name

    @property
    def is_linked(self) -> bool:
        """Always False."""
        return False


class ArrayValue:
    """A vector/colour value that writes element changes back to its socket, as bpy does."""

    __slots__ = ("_socket", "_items")

    def __init__(self, socket: Any, items: list[Any]) -> None:
        self._socket, self._items = socket, items

    def __getitem__(self, i: Any) -> Any:
        return self._items[i]

    def __setitem__(self, i: Any, value: Any) -> None:
        items = list(self._items)
        items[i] = value
        self._socket.default_value = items
        self._items = items

    def __len__(self) -> int:
        return len(self._items)

    def __iter__(self) -> Iterator[Any]:
        return iter(list(self._items))

    def __eq__(self, other: Any) -> bool:
        return list(self._items) == list(other)

    def __repr__(self) -> str:
        return repr(self._items)


class _Fields(_Opaque):
    """Base for small proxies: named fields read/written on a real object, nothing else."""

    __slots__ = ("_real",)
    _get: frozenset[str] = frozenset()
    _set: frozenset[str] = frozenset()

    def __init__(self, real: Any) -> None:
        object.__setattr__(self, "_real", real)

    def __getattr__(self, name: str) -> Any:
        if name in self._get or name in self._set:
            return _plain(getattr(self._real, name))
        raise AttributeError(f"'{type(self).__name__}' has no attribute '{name}'")

    def __setattr__(self, name: str, value: Any) -> None:
        if name not in self._set:
            raise AttributeError(f"'{name}' cannot be set here")
        setattr(self._real, name, value)


class ColorRampProxy(_Fields):
    """``node.color_ramp``."""

    __slots__ = ()
    _set = frozenset({"color_mode", "interpolation", "hue_interpolation"})

    @property
    def elements(self) -> RampElementsProxy:
        """The ramp's stops."""
        return RampElementsProxy(self._real.elements)

    def evaluate(self, position: float) -> list[float]:
        """The ramp's colour at ``position``."""
        return _plain(self._real.evaluate(float(position)))


class RampElementsProxy(_Fields):
    """``color_ramp.elements``."""

    __slots__ = ()

    def new(self, position: float) -> RampElementProxy:
        """Add a stop at ``position``."""
        return RampElementProxy(self._real.new(float(position)))

    def remove(self, element: RampElementProxy) -> None:
        """Remove a stop."""
        if not isinstance(element, RampElementProxy):
            raise TypeError("elements.remove() takes a ramp element")
        self._real.remove(element._real)

    def __getitem__(self, i: int) -> RampElementProxy:
        return RampElementProxy(self._real[i])

    def __len__(self) -> int:
        return len(self._real)

    def __iter__(self) -> Iterator[RampElementProxy]:
        return iter([RampElementProxy(e) for e in self._real])


class RampElementProxy(_Fields):
    """One colour-ramp stop."""

    __slots__ = ()
    _set = frozenset({"position", "color", "alpha"})


class CurveMappingProxy(_Fields):
    """``node.mapping`` of a curve node."""

    __slots__ = ()
    _set = frozenset({"use_clip", "clip_min_x", "clip_min_y", "clip_max_x", "clip_max_y",
                      "extend", "tone", "black_level", "white_level"})

    @property
    def curves(self) -> list[CurveProxy]:
        """The mapping's curves."""
        return [CurveProxy(c) for c in self._real.curves]

    def update(self) -> None:
        """Recompute the curve tables after edits."""
        self._real.update()

    def initialize(self) -> None:
        """Initialise the mapping (a no-op kept for 3.x programs)."""
        self._real.initialize()

    def evaluate(self, curve: CurveProxy, position: float) -> float:
        """Evaluate ``curve`` at ``position``."""
        return float(self._real.evaluate(curve._real, float(position)))


class CurveProxy(_Fields):
    """One curve of a mapping."""

    __slots__ = ()

    @property
    def points(self) -> CurvePointsProxy:
        """The curve's control points."""
        return CurvePointsProxy(self._real.points)


class CurvePointsProxy(_Fields):
    """``curve.points``."""

    __slots__ = ()

    def new(self, x: float, y: float) -> CurvePointProxy:
        """Add a point at (x, y)."""
        if len(self._real) >= 256:
            raise ProgramLimitError("curve point limit of 256 reached")
        return CurvePointProxy(self._real.new(float(x), float(y)))

    def remove(self, point: CurvePointProxy) -> None:
        """Remove a point."""
        if not isinstance(point, CurvePointProxy):
            raise TypeError("points.remove() takes a curve point")
        self._real.remove(point._real)

    def __getitem__(self, i: int) -> CurvePointProxy:
        return CurvePointProxy(self._real[i])

    def __len__(self) -> int:
        return len(self._real)

    def __iter__(self) -> Iterator[CurvePointProxy]:
        return iter([CurvePointProxy(p) for p in self._real])


class CurvePointProxy(_Fields):
    """One curve control point."""

    __slots__ = ()
    _set = frozenset({"location", "handle_type", "select"})


# -- finalize: deferred conversions over real nodes -------------------------------------------

class _Handle:
    """An output socket standing for a linked value inside a conversion."""

    __slots__ = ("socket",)

    def __init__(self, socket: Any) -> None:
        self.socket = socket


_MATH = {
    "ADD": lambda a, b: a + b, "SUBTRACT": lambda a, b: a - b,
    "MULTIPLY": lambda a, b: a * b, "MAXIMUM": max, "MINIMUM": min,
    "POWER": lambda a, b: math.pow(a, b) if a > 0 or float(b).is_integer() else 0.0,
    "GREATER_THAN": lambda a, b: 1.0 if a > b else 0.0,
}


class _Finalizer(compat.FinalizeContext):
    def __init__(self, ctx: ProgramContext, proxy: NodeProxy) -> None:
        self.ctx, self.proxy, self.node = ctx, proxy, proxy._node
        self.links = ctx.tree.links

    def is_const(self, v: Any) -> bool:
        return not isinstance(v, _Handle)

    def value(self, old_id: str) -> Any:
        d = self.proxy._deferred[old_id]
        return _Handle(d._link) if d._link is not None else d._value

    def attr(self, name: str) -> Any:
        return self.proxy._attrs33.get(name)

    def set_attr(self, name: str, value: Any) -> None:
        setattr(self.node, name, value)

    def _input(self, new_id: str) -> Any:
        sock = _find_socket(self.node.inputs, new_id)
        if sock is None:
            raise KeyError(f"{self.node.bl_idname} has no input {new_id!r}")
        return sock

    def get(self, new_id: str) -> Any:
        sock = self._input(new_id)
        if sock.is_linked:
            return _Handle(sock.links[0].from_socket)
        return _plain(sock.default_value)

    def set(self, new_id: str, value: Any) -> None:
        if new_id in self.proxy._touched:
            return  # the program set this current socket by its current name: it wins
        sock = self._input(new_id)
        for link in list(sock.links):
            self.links.remove(link)
        if isinstance(value, _Handle):
            self.links.new(value.socket, sock)
        else:
            sock.default_value = compat.convert_value(
                value, "NodeSocketColor" if isinstance(value, list) and len(value) == 4
                else "NodeSocketFloat", sock.bl_idname)

    def _new_node(self, type_name: str) -> Any:
        node = self.ctx.tree.nodes.new(type_name)
        node.location = (self.node.location[0] - 200.0, self.node.location[1])
        node.hide = True
        return node

    def _feed(self, sock: Any, value: Any) -> None:
        if isinstance(value, _Handle):
            self.links.new(value.socket, sock)
        else:
            sock.default_value = value

    def stored(self, key: str) -> Any:
        d = self.proxy._deferred.get(key)
        return d._value if d is not None else _plain(self._input(key).default_value)

    def math(self, op: str, a: Any, b: Any = 0.0, clamp: bool = False) -> Any:
        if self.is_const(a) and self.is_const(b):
            v = _MATH[op](float(a), float(b))
            return min(max(v, 0.0), 1.0) if clamp else v
        node = self._new_node("ShaderNodeMath")
        node.operation = op
        node.use_clamp = clamp
        self._feed(node.inputs[0], a)
        self._feed(node.inputs[1], b)
        return _Handle(node.outputs[0])

    def clamp(self, value: Any, lo: float, hi: float) -> Any:
        if self.is_const(value):
            return min(max(float(value), lo), hi)
        node = self._new_node("ShaderNodeClamp")
        node.clamp_type = "MINMAX"
        self._feed(_find_socket(node.inputs, "Value"), value)
        _find_socket(node.inputs, "Min").default_value = lo
        _find_socket(node.inputs, "Max").default_value = hi
        return _Handle(_find_socket(node.outputs, "Result"))

    def mix(self, fac: Any, a: Any, b: Any) -> Any:
        if self.is_const(fac) and self.is_const(a) and self.is_const(b):
            f = float(fac)
            return [x + (y - x) * f for x, y in zip(a, b, strict=True)]
        node = self._new_node("ShaderNodeMix")
        node.data_type = "RGBA"
        self._feed(_find_socket(node.inputs, "Factor_Float"), fac)
        self._feed(_find_socket(node.inputs, "A_Color"), a)
        self._feed(_find_socket(node.inputs, "B_Color"), b)
        return _Handle(_find_socket(node.outputs, "Result_Color"))

    def reroute_output(self, new_id: str, through: Callable[[Any], Any]) -> None:
        out = _find_socket(self.node.outputs, new_id)
        targets = [lk.to_socket for lk in out.links]
        result = through(_Handle(out))  # built even when nothing is linked, as Blender does
        for link in list(out.links):
            if link.to_socket in targets:
                self.links.remove(link)
        for sock in targets:
            self.links.new(result.socket, sock)

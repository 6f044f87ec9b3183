# SPDX-License-Identifier: GPL-3.0-or-later
"""A program's nodes and their sockets.

In the ``3.3`` dialect socket indices are resolved in 3.3 layouts, removed node types are
replaced and 3.3 defaults are materialised (:mod:`matfarm.materials.compat`); inputs whose
conversion waits for :func:`~matfarm.materials.program_api.finalize.finalize` are deferred, and
3.3 sockets this Blender lacks are dropped.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING, Any

from matfarm.materials import compat
from matfarm.materials.program_api.curves import ColorRampProxy, CurveMappingProxy
from matfarm.materials.program_api.policy import _SIMPLE_PROP_TYPES, NODE_FIELDS, _node_prop
from matfarm.materials.program_api.values import (
    ArrayValue,
    GroupRef,
    _find_socket,
    _Opaque,
    _plain,
    _try_set,
    _try_setattr,
)

if TYPE_CHECKING:
    from matfarm.materials.program_api.context import ProgramContext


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
        shim, node = self._shim, self._node
        self._default_inputs_33()
        self._default_attrs_33()
        for name, value in shim.init.items():
            setattr(node, name, value)
        for ident, value in shim.input_init.items():
            real = _find_socket(node.inputs, ident)
            if real is not None:
                real.default_value = value
        if shim.note:
            self._ctx.note(shim.note)

    def _default_inputs_33(self) -> None:
        """Set up the deferred 3.3 inputs; write every other 3.3 default onto its socket."""
        shim, layout, node = self._shim, self._layout, self._node
        for info in layout.inputs:
            if info.identifier in shim.deferred:
                self._deferred[info.identifier] = DeferredSocket(self, info)
                continue
            new_id = shim.inputs.get(info.identifier, info.identifier)
            real = _find_socket(node.inputs, new_id) if new_id else None
            if real is not None and info.default is not None and hasattr(real, "default_value"):
                _try_set(real, compat.convert_value(info.default, info.type, real.bl_idname))

    def _default_attrs_33(self) -> None:
        """Record the 3.3 attribute defaults and write them onto the current properties."""
        shim, layout, node = self._shim, self._layout, self._node
        for name, meta in layout.properties.items():
            if meta.get("type") in _SIMPLE_PROP_TYPES and "default" in meta:
                self._attrs33[name] = meta["default"]
                new_name = shim.attrs.get(name, name)
                if hasattr(node, new_name):
                    _try_setattr(node, new_name, compat.map_enum(shim, name, meta["default"]))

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
                return SocketProxy(self, _named_socket(real_list, key), None)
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
                real = _named_socket(real_list, key)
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


def _named_socket(sockets: Any, key: str) -> Any:
    """The socket ``key`` (identifier, else name) or bpy's KeyError."""
    real = _find_socket(sockets, key, by_name=True)
    if real is None:
        raise KeyError(f"bpy_prop_collection[key]: key \"{key}\" not found")
    return real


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

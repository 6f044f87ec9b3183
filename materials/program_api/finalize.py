# SPDX-License-Identifier: GPL-3.0-or-later
"""After the program: its own view of the tree, and the deferred 3.3 conversions.

:func:`program_view` reads the program's nodes in the terms it used; :func:`finalize` then runs
the deferred conversions of :mod:`matfarm.materials.compat` over the real nodes.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from matfarm.materials import compat
from matfarm.materials.program_api.values import _find_socket, _plain

if TYPE_CHECKING:
    from matfarm.materials.program_api.context import ProgramContext
    from matfarm.materials.program_api.node import NodeProxy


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
        out.append(_current_view(proxy) if proxy._shim is None else _view_33(proxy))
    return out


def _current_view(proxy: NodeProxy) -> ProgramNode:
    """A node without a shim: its real sockets are the program's."""
    node = proxy._node
    ids_in = {s.identifier: s.identifier for s in node.inputs}
    ids_out = {s.identifier: s.identifier for s in node.outputs}
    inputs = {s.identifier: _plain(s.default_value) for s in node.inputs
              if not s.is_linked and hasattr(s, "default_value")}
    return ProgramNode(node, proxy._requested, inputs, None, ids_in, ids_out, ())


def _view_33(proxy: NodeProxy) -> ProgramNode:
    """A shimmed node in its 3.3 layout."""
    node = proxy._node
    inputs, ids_in, held = _inputs_33(proxy)
    ids_out = _output_ids_33(proxy)
    return ProgramNode(node, proxy._requested, inputs, dict(proxy._attrs33), ids_in,
                       ids_out, tuple(held))


def _inputs_33(proxy: NodeProxy) -> tuple[dict[str, Any], dict[str, str], list[tuple[Any, str]]]:
    """Unlinked 3.3 input values, real -> 3.3 input identifiers, and links held by deferred
    inputs."""
    node, shim, layout = proxy._node, proxy._shim, proxy._layout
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
    return inputs, ids_in, held


def _output_ids_33(proxy: NodeProxy) -> dict[str, str]:
    """Real -> 3.3 output identifiers."""
    node, shim, layout = proxy._node, proxy._shim, proxy._layout
    ids_out = {}
    for info in layout.outputs:
        new_id = shim.outputs.get(info.identifier, info.identifier)
        real = _find_socket(node.outputs, new_id)
        if real is not None:
            ids_out[real.identifier] = info.identifier
    return ids_out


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

# SPDX-License-Identifier: GPL-3.0-or-later
"""``material.node_tree``, its ``nodes`` and its ``links``."""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

from matfarm.materials import compat
from matfarm.materials.program_api.node import DeferredSocket, DroppedSocket, NodeProxy, SocketProxy
from matfarm.materials.program_api.policy import (
    DENIED_NODE_TYPES,
    EXTRA_NODE_TYPES,
    PASS_THROUGH,
    allowed_node_types,
)
from matfarm.materials.program_api.values import _Opaque
from matfarm.materials.sandbox import PolicyViolation, ProgramLimitError

if TYPE_CHECKING:
    from matfarm.materials.program_api.context import ProgramContext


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

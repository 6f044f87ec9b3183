# SPDX-License-Identifier: GPL-3.0-or-later
"""One program run: the real tree, the dialect, the limits and the notes it shares.

In the ``3.3`` dialect the proxies apply :mod:`matfarm.materials.compat`; in the ``5.0``
dialect indices and types pass through to the running Blender unchanged. Either way names and
identifiers work.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from matfarm.materials.program_api.bpy_module import BpyProxy, MaterialProxy
from matfarm.materials.program_api.node import NodeProxy
from matfarm.materials.sandbox import SafeMath

DIALECTS = ("3.3", "5.0")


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

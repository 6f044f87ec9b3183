# SPDX-License-Identifier: GPL-3.0-or-later
"""Small values and helpers the proxies share: plain copies, opaque printing, array values."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any


def _plain(value: Any) -> Any:
    if isinstance(value, (bool, int, float, str)) or value is None:
        return value
    try:
        return [_plain(v) for v in value]
    except TypeError:
        return str(value)


class _Opaque:
    """Proxies print as their kind only (no memory addresses reach a program)."""

    __slots__ = ()

    def __repr__(self) -> str:
        return f"<{type(self).__name__}>"

    __str__ = __repr__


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

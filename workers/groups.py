# SPDX-License-Identifier: GPL-3.0-or-later
"""The node-group library: named node groups in ``.blend`` files, listed in ``index.json``.

The VLMaterial model refers to node groups by name (``bpy.data.node_groups['Name']``); the
render worker resolves each name from a folder laid out as::

    LIBRARY/index.json          {"groups": {"Name": {"file": "x.blend", "source_name": "Name"}}}
    LIBRARY/x.blend

``source_name`` is the group's name inside the file (defaults to the key). Files must lie inside
the library folder.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from matfarm.errors import ConfigError

INDEX_FILE = "index.json"


class NodeGroupLibrary:
    """Loads library node groups into the running Blender on demand."""

    def __init__(self, root: str | Path | None) -> None:
        self.root = Path(root).resolve() if root else None
        self.entries: dict[str, dict[str, str]] = {}
        if self.root is not None:
            index = self.root / INDEX_FILE
            if not index.is_file():
                raise ConfigError(f"node-group library {self.root} has no {INDEX_FILE}")
            data = json.loads(index.read_text(encoding="utf-8"))
            self.entries = dict(data.get("groups", {}))

    def names(self) -> list[str]:
        """Names of the groups the library offers."""
        return sorted(self.entries)

    def _path(self, name: str) -> Path:
        entry = self.entries[name]
        path = (self.root / entry["file"]).resolve()
        if self.root not in path.parents:
            raise ConfigError(f"node group {name!r} points outside the library: {entry['file']}")
        return path

    def load(self, bpy: Any, name: str) -> Any:
        """The group called ``name``, appended into the current file; ``None`` if unknown."""
        if name not in self.entries:
            return None
        existing = bpy.data.node_groups.get(name)
        if existing is not None and existing.library is None:
            return existing
        source = self.entries[name].get("source_name", name)
        with bpy.data.libraries.load(str(self._path(name)), link=False) as (src, dst):
            if source not in src.node_groups:
                raise ConfigError(f"{self._path(name)} has no node group {source!r}")
            dst.node_groups = [source]
        group = dst.node_groups[0]
        group.name = name
        return group

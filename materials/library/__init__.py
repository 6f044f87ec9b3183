# SPDX-License-Identifier: GPL-3.0-or-later
"""The shipped material library: plain programs in ``<family>/<name>.py``, with header tags.

Each file begins with ``# matfarm: dialect=named blender=5.0`` and ``# family:``, ``# name:``,
``# tags:`` lines; :func:`entries` lists them. They run through the same sandbox as model output.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

LIBRARY_DIR = Path(__file__).parent


@dataclass(frozen=True)
class LibraryEntry:
    """One library material."""

    key: str
    """``family/file-stem``, unique."""
    name: str
    """Human-readable name."""
    family: str
    """Material family (brick, wood, metal, ...)."""
    tags: tuple[str, ...]
    """Free tags."""
    path: Path
    """The program file."""

    @property
    def source(self) -> str:
        """The program text."""
        return self.path.read_text(encoding="utf-8")


def _header(path: Path) -> dict[str, str]:
    fields = {}
    for line in path.read_text(encoding="utf-8").splitlines()[:8]:
        if line.startswith("# ") and ":" in line:
            key, _, value = line[2:].partition(":")
            fields[key.strip()] = value.strip()
    return fields


@functools.cache
def entries() -> tuple[LibraryEntry, ...]:
    """Every library material, sorted by key."""
    out = []
    for path in sorted(LIBRARY_DIR.glob("*/*.py")):
        head = _header(path)
        out.append(LibraryEntry(
            key=f"{path.parent.name}/{path.stem}", name=head.get("name", path.stem),
            family=head.get("family", path.parent.name),
            tags=tuple(t.strip() for t in head.get("tags", "").split(",") if t.strip()),
            path=path))
    return tuple(out)


def families() -> dict[str, list[LibraryEntry]]:
    """Entries grouped by family."""
    out: dict[str, list[LibraryEntry]] = {}
    for e in entries():
        out.setdefault(e.family, []).append(e)
    return out

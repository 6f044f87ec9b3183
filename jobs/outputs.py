# SPDX-License-Identifier: GPL-3.0-or-later
"""The files of one run's output folder: every name and pattern in one place.

A run folder (``matfarm run --out``, a service job's artifact folder, ``runs/<config>/<item>``
of an evaluation) holds ``input.jpg``, ``best.py``, ``best_vlmaterial.py``, ``best.jpg``,
``best.blend``, ``result.json`` and ``candidates/cand_<index>.<ext>``: the index zero-padded to
at least three digits (``cand_007.jpg``; N may be up to 10,000, so ``cand_1234.jpg`` too), the
extensions ``.py``, ``.jpg``, ``.blend`` and ``_response.txt``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

INPUT = "input.jpg"
BEST_PROGRAM = "best.py"
BEST_PROGRAM_33 = "best_vlmaterial.py"
BEST_RENDER = "best.jpg"
BEST_BLEND = "best.blend"
RESULT = "result.json"
CANDIDATES = "candidates"
TOP_LEVEL = (INPUT, BEST_PROGRAM, BEST_PROGRAM_33, BEST_RENDER, BEST_BLEND, RESULT)
"""The top-level files a user may download."""
CANDIDATE_EXTS = (".py", ".jpg", ".blend", "_response.txt")
CANDIDATE = re.compile(r"cand_(\d{3,})(\.py|\.jpg|\.blend|_response\.txt)")
"""A candidate file's name (``fullmatch``): its index and its extension."""
DOWNLOAD = re.compile(rf"{CANDIDATES}/{CANDIDATE.pattern}")
"""A downloadable candidate file, relative to the run folder (``fullmatch``)."""


def candidate_name(index: int, ext: str) -> str:
    """``cand_<index>`` with ``ext`` (one of :data:`CANDIDATE_EXTS`)."""
    if ext not in CANDIDATE_EXTS or index < 0:
        raise ValueError(f"no candidate file {index}{ext}")
    return f"cand_{index:03d}{ext}"


def candidate_index(name: str) -> int | None:
    """The index of a candidate file name or path (``None``: not a candidate file)."""
    found = CANDIDATE.fullmatch(Path(name).name)
    return int(found.group(1)) if found else None


@dataclass(frozen=True)
class RunFolder:
    """The files of one run folder ``root``."""

    root: Path

    @property
    def input(self) -> Path:
        return self.root / INPUT

    @property
    def best_program(self) -> Path:
        return self.root / BEST_PROGRAM

    @property
    def best_program_33(self) -> Path:
        return self.root / BEST_PROGRAM_33

    @property
    def best_render(self) -> Path:
        return self.root / BEST_RENDER

    @property
    def best_blend(self) -> Path:
        return self.root / BEST_BLEND

    @property
    def result(self) -> Path:
        return self.root / RESULT

    @property
    def candidates(self) -> Path:
        return self.root / CANDIDATES

    def candidate(self, index: int, ext: str) -> Path:
        """``candidates/cand_<index><ext>``."""
        return self.candidates / candidate_name(index, ext)

    def candidate_files(self) -> list[Path]:
        """Every candidate file there is, by index then name."""
        if not self.candidates.is_dir():
            return []
        found = [p for p in self.candidates.iterdir() if candidate_index(p.name) is not None]
        return sorted(found, key=lambda p: (candidate_index(p.name), p.name))

    def downloads(self) -> list[str]:
        """The downloadable files present, relative to the root: the top-level ones by name,
        then the candidates' by index."""
        names = sorted(n for n in TOP_LEVEL if (self.root / n).is_file())
        return names + [f"{CANDIDATES}/{p.name}" for p in self.candidate_files()]


def downloadable(name: str) -> bool:
    """Whether ``name`` (relative to a run folder) is a file users may download."""
    return name in TOP_LEVEL or DOWNLOAD.fullmatch(name) is not None

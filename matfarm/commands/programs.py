# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared by the program commands: read a program or .blend material into graphs."""

from __future__ import annotations

import sys
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from matfarm.errors import InputError
from matfarm.materials.graph import MaterialGraph
from matfarm.settings import load_settings


@dataclass(frozen=True)
class Described:
    """A material read back from a Blender worker."""

    graph: MaterialGraph
    """The tree as the running Blender holds it."""
    program_graph: MaterialGraph | None
    """The graph in the program's own 3.3 terms (3.3 programs only)."""
    dialect: str
    """``3.3``, ``5.0`` (programs) or ``blend``."""

    def level(self, current: bool = False) -> MaterialGraph:
        """The program-level graph (3.3 programs) unless ``current``; else the tree's."""
        if not current and self.program_graph is not None:
            return self.program_graph
        return self.graph


def add_input_options(p: Any) -> None:
    """Options every program command takes."""
    p.add_argument("--source-dialect", choices=("auto", "3.3", "5.0"), default="auto",
                   help="Blender API a .py input targets (auto: header, else 3.3)")
    p.add_argument("--material", default=None,
                   help="material to take from a .blend input (default: first by name)")


def read_input(path: Path) -> tuple[str, bytes]:
    """(source, blend bytes) of a .py or .blend input; InputError when unreadable."""
    try:
        if path.suffix.lower() == ".blend":
            return "", path.read_bytes()
        return path.read_text(encoding="utf-8"), b""
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"{path}: {err}") from err


def describe_inputs(paths: list[Path], source_dialect: str = "auto",
                    material: str | None = None) -> list[Described | str]:
    """Each input's graphs, or an error text for one that fails (in one Blender worker)."""
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.supervisor import Supervisor, WorkerSettings

    env = load_settings()
    inputs = [read_input(p) for p in paths]
    out: list[Described | str] = []
    with Supervisor(WorkerSettings.from_settings(env)) as sup:
        for (source, blend), path in zip(inputs, paths, strict=True):
            res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=source,
                                           name=path.stem, dialect=source_dialect,
                                           blend_file=blend, material=material,
                                           render=False, describe=True))
            if res.graph is None:
                out.append(f"{res.error_kind}: {res.reason}")
                continue
            out.append(Described(res.graph, res.program_graph,
                                 "blend" if blend else res.dialect))
    return out


def warn(command: str, text: str) -> None:
    """A warning line on stderr."""
    sys.stderr.write(f"matfarm {command}: {text}\n")

# SPDX-License-Identifier: GPL-3.0-or-later
"""Execute one untrusted program into the studio's material, through the sandbox."""

from __future__ import annotations

import re
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from matfarm.materials import program_api
from matfarm.materials.sandbox import check_program, run_program

_HEADER = re.compile(r"^#\s*matfarm\b.*?\bblender\s*[=:]\s*(\d+)\.(\d+)", re.IGNORECASE)


def detect_dialect(source: str, requested: str = "auto") -> str:
    """``3.3`` or ``5.0``: the request's choice, else a ``# matfarm: blender=X.Y`` header.

    Without a header a program is taken as Blender 3.3, the API the VLMaterial models write.
    """
    if requested != "auto":
        return requested
    for line in source.splitlines()[:10]:
        m = _HEADER.match(line.strip())
        if m:
            return "5.0" if int(m.group(1)) >= 4 else "3.3"
    return "3.3"


@dataclass(frozen=True)
class ExecOutcome:
    """What running a program produced."""

    notes: tuple[str, ...]
    """Compatibility rewrites applied."""
    node_count: int
    """Nodes in the material afterwards."""
    exec_s: float
    """Seconds spent (check, run and conversions)."""
    stdout: str
    """What the program printed (truncated)."""
    groups: tuple[str, ...]
    """Node groups the program used."""
    record: Any = None
    """What ``before_finalize`` returned (the program-level graph, when asked for)."""


def execute_program(material: Any, source: str, dialect: str,
                    group_loader: Any = None, max_nodes: int = 256,
                    before_finalize: Callable[[program_api.ProgramContext], Any] | None = None,
                    ) -> ExecOutcome:
    """Check ``source``, run it against ``material`` (already emptied) and finalize compat.

    ``before_finalize(ctx)`` sees the tree as the program left it, before the deferred 3.3
    conversions. Raises the sandbox's PolicyViolation / ProgramSyntaxError /
    ProgramRuntimeError.
    """
    start = time.perf_counter()
    checked = check_program(source)
    ctx = program_api.ProgramContext(material, dialect=dialect, group_loader=group_loader,
                                     max_nodes=max_nodes)
    mat_proxy, modules = program_api.make_environment(ctx)
    printed = run_program(checked, mat_proxy, modules)
    record = before_finalize(ctx) if before_finalize is not None else None
    program_api.finalize(ctx)
    return ExecOutcome(notes=tuple(ctx.notes), node_count=len(material.node_tree.nodes),
                       exec_s=time.perf_counter() - start, stdout=printed,
                       groups=tuple(ctx.groups_used), record=record)

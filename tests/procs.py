# SPDX-License-Identifier: GPL-3.0-or-later
"""The render workers' Blender children of one process tree, read from /proc (Linux)."""

from __future__ import annotations

import os
from pathlib import Path

CHILD = "matfarm.workers.child"
"""What a render worker's Blender child has on its command line."""


def _stat(pid: int) -> tuple[str, int]:
    """(state, parent pid) of a process."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(") ", 1)[1].split()
    return fields[0], int(fields[1])


def blender_children(ancestor: int) -> dict[int, float]:
    """Resident memory (MiB) by pid of every live Blender child below process ``ancestor``
    (a runner, a test); Blender processes of other trees are left out, and so is the
    bubblewrap sandbox around a strict child (its command line names the child too)."""
    out = {}
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            if CHILD not in (entry / "cmdline").read_bytes().decode(errors="replace"):
                continue
            if (entry / "comm").read_text().strip() == "bwrap":
                continue  # the sandbox around a strict child, not the child
            state, parent = _stat(int(entry.name))
            while parent > 1 and parent != ancestor:
                parent = _stat(parent)[1]
            if state == "Z" or parent != ancestor:
                continue
            for line in (entry / "status").read_text().splitlines():
                if line.startswith("VmRSS:"):
                    out[int(entry.name)] = int(line.split()[1]) / 1024
        except OSError:
            continue  # gone meanwhile
    return out


def cpu_times(pid: int) -> tuple[float, float]:
    """(user, system) CPU seconds of process ``pid`` so far, every thread that ever ran."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(") ", 1)[1].split()
    tick = os.sysconf("SC_CLK_TCK")
    return int(fields[11]) / tick, int(fields[12]) / tick


def cpu_seconds(pid: int) -> float:
    """CPU time (user + system, every thread that ever ran) of process ``pid`` so far."""
    return sum(cpu_times(pid))

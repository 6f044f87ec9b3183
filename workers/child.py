# SPDX-License-Identifier: GPL-3.0-or-later
"""Entry point of a render-worker child process (started by the supervisor, never by hand).

    python -m matfarm.workers.child --in-fd R --out-fd W --workdir DIR --settings JSON

Requests arrive as frames on fd R, results leave on fd W; Blender's own output goes to the
stdout/stderr the supervisor gave the process.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import time
from pathlib import Path

import msgspec


def _limit_resources(address_space_mb: int, file_size_mb: int = 0, open_files: int = 0,
                     processes: int = 0) -> None:
    """Hard limits of this process (0: leave that one): address space, file size, open files,
    processes and threads (RLIMIT_NPROC: counted per user, so only set inside a user
    namespace of its own). Never a core dump."""
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    for which, value in ((resource.RLIMIT_AS, address_space_mb * 2**20),
                         (resource.RLIMIT_FSIZE, file_size_mb * 2**20),
                         (resource.RLIMIT_NOFILE, open_files),
                         (resource.RLIMIT_NPROC, processes)):
        if value > 0:
            resource.setrlimit(which, (value, value))


def _pin(cpus: int) -> set[int] | None:
    """Restrict this process to ``cpus`` of its allowed CPUs while Blender starts (0: leave it);
    returns the full set to widen back to afterwards.

    Blender sizes its task pool (oneTBB) from the CPUs it may run on when bpy is imported. A
    1-thread Cycles render in a pool sized for every core keeps one idle pool thread spinning
    in ``sched_yield`` on another core for the whole render (BENCHMARKS.md, "Render-pool
    scaling"), so two 1-thread workers on two cores were no faster than one.
    Started on ``cpus`` CPUs, the pool has room for exactly the render threads; widening the
    affinity afterwards lets the kernel place those threads anywhere, so workers sharing a node
    need no core assignment between them.
    """
    allowed = os.sched_getaffinity(0)
    if cpus <= 0 or cpus >= len(allowed):
        return None
    os.sched_setaffinity(0, sorted(allowed)[:cpus])
    return allowed


def _widen(cpus: set[int]) -> None:
    """Let every thread of this process run on ``cpus`` again: threads started while pinned
    (the task pool's among them) kept the narrow mask, and affinity is per thread."""
    for task in Path("/proc/self/task").iterdir():
        try:
            os.sched_setaffinity(int(task.name), cpus)
        except OSError:
            continue  # the thread ended meanwhile


def main(argv: list[str] | None = None) -> int:
    """Serve requests until Shutdown or end of input."""
    parser = argparse.ArgumentParser(prog="matfarm.workers.child")
    parser.add_argument("--in-fd", type=int, required=True)
    parser.add_argument("--out-fd", type=int, required=True)
    parser.add_argument("--workdir", required=True)
    parser.add_argument("--settings", required=True)
    parser.add_argument("--groups", default=None)
    parser.add_argument("--max-nodes", type=int, default=256)
    parser.add_argument("--address-space-mb", type=int, default=0)
    parser.add_argument("--pool-cpus", type=int, default=0,
                        help="size Blender's task pool for this many render threads (0: all)")
    parser.add_argument("--file-size-mb", type=int, default=0)
    parser.add_argument("--open-files", type=int, default=0)
    parser.add_argument("--processes", type=int, default=0)
    args = parser.parse_args(argv)
    started = time.perf_counter()
    _limit_resources(args.address_space_mb, args.file_size_mb, args.open_files,
                     args.processes)
    workdir = Path(args.workdir)
    os.chdir(workdir)
    widen = _pin(args.pool_cpus)

    from matfarm.workers import protocol
    from matfarm.workers.settings import RenderSettings
    from matfarm.workers.worker import BlenderWorker

    settings = msgspec.json.decode(args.settings, type=RenderSettings)
    worker = BlenderWorker(settings, workdir, group_library=args.groups,
                           max_nodes=args.max_nodes)
    if widen:
        _widen(widen)
    rx = os.fdopen(args.in_fd, "rb", buffering=0)
    tx = os.fdopen(args.out_fd, "wb")
    version = ".".join(str(v) for v in worker.bpy.app.version)
    protocol.write_frame(tx, protocol.Ready(pid=os.getpid(), blender=version,
                                            startup_s=time.perf_counter() - started))
    while True:
        payload = protocol.read_frame(rx)
        if payload is None:
            return 0
        msg = protocol.decode(payload, protocol.RenderRequest | protocol.Shutdown)
        if isinstance(msg, protocol.Shutdown):
            return 0
        protocol.write_frame(tx, worker.handle(msg))


if __name__ == "__main__":
    sys.exit(main())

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


def _limit_resources(address_space_mb: int) -> None:
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    if address_space_mb > 0:
        limit = address_space_mb * 2**20
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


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
    args = parser.parse_args(argv)
    started = time.perf_counter()
    _limit_resources(args.address_space_mb)
    workdir = Path(args.workdir)
    os.chdir(workdir)

    from matfarm.workers import protocol
    from matfarm.workers.studio import RenderSettings
    from matfarm.workers.worker import BlenderWorker

    settings = msgspec.json.decode(args.settings, type=RenderSettings)
    worker = BlenderWorker(settings, workdir, group_library=args.groups,
                           max_nodes=args.max_nodes)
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

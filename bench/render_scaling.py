# SPDX-License-Identifier: GPL-3.0-or-later
"""Render-pool scaling on this machine: throughput of 1 and W render workers, side by side.

Configurations, each rendering the same program the same number of times (after one warm-up
render per worker), workers fed from one queue by threads of this process (no Ray):

* ``1x1``: one worker, one render thread (one render slot);
* ``Wx1``: W workers with one render thread each (W = the CPUs this process may use);
* ``Wx1-unsized``: the same with each child's Blender task pool left at its default size
  (every CPU), the way workers ran before ``workers/child.py`` sized it; the idle pool thread
  then spins in ``sched_yield`` beside every 1-thread render;
* ``1xall``: one worker rendering with every core.

For each: renders per second, and the CPU seconds (user, system) the Blender children spent
per render, read from /proc.

    .venv/bin/python bench/render_scaling.py [--renders 6] [--samples 8] [PROGRAM.py]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import threading
import time
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.workers import supervisor as supervisor_module  # noqa: E402
from matfarm.workers.protocol import RenderRequest  # noqa: E402
from matfarm.workers.settings import RenderSettings  # noqa: E402
from matfarm.workers.supervisor import Supervisor, WorkerSettings  # noqa: E402
from tests.procs import cpu_times as _cpu  # noqa: E402


def measure(source: str, workers: int, settings: RenderSettings, renders: int) -> dict:
    """Render ``source`` ``renders`` times on ``workers`` supervised workers."""
    sups = [Supervisor(WorkerSettings(render=settings)) for _ in range(workers)]

    def req() -> RenderRequest:
        return RenderRequest(request_id=uuid.uuid4().hex, source=source, settings=settings)

    try:
        for s in sups:
            s.render(req())  # start and warm up
        before = {s.pid: _cpu(s.pid) for s in sups}
        start = time.perf_counter()
        bad = _render_all(sups, req, renders)
        wall = time.perf_counter() - start
        after = {pid: _cpu(pid) for pid in before}
        if bad or any(s.starts != 1 for s in sups):
            raise RuntimeError(f"renders failed or workers restarted: {bad}")
    finally:
        for s in sups:
            s.close()
    user = sum(after[p][0] - before[p][0] for p in before)
    system = sum(after[p][1] - before[p][1] for p in before)
    return {"workers": workers, "threads": settings.threads, "renders": renders,
            "wall_s": round(wall, 2), "renders_per_s": round(renders / wall, 4),
            "user_s_per_render": round(user / renders, 2),
            "system_s_per_render": round(system / renders, 2)}


def _render_all(sups: list[Supervisor], req, renders: int) -> list[str]:
    """``renders`` requests shared out to the workers, one thread each, each taking the next
    request when it is free; the reasons of the renders that failed."""
    left, lock, bad = [renders], threading.Lock(), []

    def serve(sup: Supervisor) -> None:
        while True:
            with lock:
                if left[0] == 0:
                    return
                left[0] -= 1
            res = sup.render(req())
            if not res.jpeg_bytes:
                bad.append(res.reason)

    threads = [threading.Thread(target=serve, args=(s,)) for s in sups]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return bad


def main() -> None:
    """Run the four configurations and print one JSON line each, then the ratios."""
    ap = argparse.ArgumentParser()
    ap.add_argument("program", nargs="?", type=Path,
                    default=ROOT / "tests/corpus/compat33/01_red_brick_wall.py")
    ap.add_argument("--renders", type=int, default=6)
    ap.add_argument("--samples", type=int, default=8)
    args = ap.parse_args()
    source = args.program.read_text()
    cpus = len(os.sched_getaffinity(0))
    one = RenderSettings(samples=args.samples, threads=1)
    rows = {}
    sized = supervisor_module.pool_cpus
    for name, workers, settings, unsized in [
            ("1x1", 1, one, False), (f"{cpus}x1", cpus, one, False),
            (f"{cpus}x1-unsized", cpus, one, True),
            ("1xall", 1, one.replace(threads=0), False)]:
        supervisor_module.pool_cpus = (lambda render: 0) if unsized else sized
        rows[name] = dict(measure(source, workers, settings, args.renders), config=name,
                          program=args.program.name, samples=args.samples)
        print(json.dumps(rows[name]), flush=True)  # noqa: T201
    supervisor_module.pool_cpus = sized
    rate = {k: v["renders_per_s"] for k, v in rows.items()}
    print(json.dumps({"summary": {  # noqa: T201
        "cpus": cpus,
        f"{cpus}x1_over_1x1": round(rate[f"{cpus}x1"] / rate["1x1"], 3),
        f"{cpus}x1_unsized_over_1x1": round(rate[f"{cpus}x1-unsized"] / rate["1x1"], 3),
        f"{cpus}x1_over_1xall": round(rate[f"{cpus}x1"] / rate["1xall"], 3)}}), flush=True)


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""Resident memory of one persistent Blender child over many consecutive programs.

Cycles through the 3.3 corpus (and the hostile corpus's contained attacks, if --hostile) in one
child without recycling and reports the child's RSS after each request, then the drift.

    .venv/bin/python bench/worker_memory.py [--renders 500] [--samples 1] [--resolution 512]
        [--minutes M]   # a soak: stop after M minutes of rendering (or --renders, if sooner)
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.workers.protocol import RenderRequest  # noqa: E402
from matfarm.workers.settings import RenderSettings  # noqa: E402
from matfarm.workers.supervisor import Supervisor, WorkerSettings  # noqa: E402


def main() -> None:
    """Render, sample memory, print JSON."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--renders", type=int, default=500)
    ap.add_argument("--samples", type=int, default=1)
    ap.add_argument("--resolution", type=int, default=512)
    ap.add_argument("--minutes", type=float, default=None)
    args = ap.parse_args()
    settings = RenderSettings(samples=args.samples, resolution=args.resolution)
    progs = [p.read_text() for p in sorted((ROOT / "tests/corpus/compat33").glob("*.py"))]
    rss, t0 = [], time.perf_counter()
    with Supervisor(WorkerSettings(render=settings, max_renders=10**9,
                                   recycle_rss_mb=10**9)) as sup:
        for i in range(args.renders):
            if args.minutes is not None and time.perf_counter() - t0 > 60 * args.minutes:
                break
            res = sup.render(RenderRequest(request_id=uuid.uuid4().hex,
                                           source=progs[i % len(progs)], settings=settings))
            rss.append(res.rss_mb)
            if i % 50 == 0:
                print(json.dumps({"render": i, "rss_mb": res.rss_mb}), flush=True)
        starts = sup.starts
    window = max(1, len(rss) // 10)
    print(json.dumps({
        "summary": True, "renders": len(rss), "samples": args.samples,
        "resolution": args.resolution, "child_starts": starts,
        "rss_first_window_mb": sum(rss[window:2 * window]) / window,
        "rss_last_window_mb": sum(rss[-window:]) / window, "rss_max_mb": max(rss),
        "wall_s": time.perf_counter() - t0, "minutes_limit": args.minutes}))


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""Cost of the OS sandbox: a render request through a strict worker against today's (off).

Two supervised workers, one ``MATFARM_ISOLATION=strict`` (bubblewrap namespaces, seccomp,
clean environment, rlimits) and one ``off``, both alive for the whole run; every program is
rendered by each in turn (interleaved, so machine load falls on both alike) ``--repeats``
times after one warm-up render each. Per program: the median request wall time (what
``Supervisor.render`` takes, pipe round trip included) for both, and their ratio. Then the
start-up of a fresh child (bwrap set-up + bpy import + studio), ``--starts`` times each.

    .venv/bin/python bench/isolation.py [--repeats 5] [--samples 8] [--starts 3]
        [--resolution 512] [PROGRAM.py...]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.workers.protocol import RenderRequest  # noqa: E402
from matfarm.workers.settings import RenderSettings  # noqa: E402
from matfarm.workers.supervisor import Supervisor, WorkerSettings  # noqa: E402

MODES = ("strict", "off")
DEFAULT = ["01_red_brick_wall", "05_crushed_velvet", "26_weathered_concrete"]


def _timed(sup: Supervisor, source: str, settings: RenderSettings) -> float:
    start = time.perf_counter()
    res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=source,
                                   settings=settings))
    wall = time.perf_counter() - start
    if not res.jpeg_bytes:
        raise RuntimeError(f"{sup.isolation}: {res.error_kind}: {res.reason}")
    return wall


def main() -> None:
    """Print one JSON line per program and one for start-up, then the summary ratios."""
    ap = argparse.ArgumentParser()
    ap.add_argument("programs", nargs="*", type=Path,
                    default=[ROOT / f"tests/corpus/compat33/{n}.py" for n in DEFAULT])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--samples", type=int, default=8)
    ap.add_argument("--starts", type=int, default=3)
    ap.add_argument("--resolution", type=int, default=512)
    args = ap.parse_args()
    settings = RenderSettings(samples=args.samples, resolution=args.resolution)
    sups = {m: Supervisor(WorkerSettings(render=settings, isolation=m)) for m in MODES}
    rows = []
    try:
        for mode, sup in sups.items():
            if sup.isolation != mode:
                raise SystemExit(f"isolation {mode} is not available here")
        for path in args.programs:
            source = path.read_text()
            times = {m: [] for m in MODES}
            for sup in sups.values():
                _timed(sup, source, settings)  # warm-up: first use of the program's nodes
            for i in range(args.repeats):
                order = MODES if i % 2 == 0 else MODES[::-1]
                for m in order:
                    times[m].append(_timed(sups[m], source, settings))
            row = {"program": path.stem, "repeats": args.repeats, "samples": args.samples,
                   "resolution": args.resolution,
                   **{f"{m}_s": round(statistics.median(t), 3) for m, t in times.items()}}
            row["strict_over_off"] = round(row["strict_s"] / row["off_s"], 4)
            rows.append(row)
            print(json.dumps(row), flush=True)
        starts = {m: [] for m in MODES}
        for _ in range(args.starts):
            for m, sup in sups.items():
                sup.recycle()
                t0 = time.perf_counter()
                sup.start()
                starts[m].append(time.perf_counter() - t0)
        start_row = {"startup": True, **{f"{m}_s": round(statistics.median(t), 3)
                                         for m, t in starts.items()}}
        start_row["strict_over_off"] = round(start_row["strict_s"] / start_row["off_s"], 4)
        print(json.dumps(start_row), flush=True)
    finally:
        for sup in sups.values():
            sup.close()
    ratios = [r["strict_over_off"] for r in rows]
    print(json.dumps({"summary": True, "median_render_ratio": statistics.median(ratios),
                      "max_render_ratio": max(ratios),
                      "startup_ratio": start_row["strict_over_off"]}))


if __name__ == "__main__":
    main()

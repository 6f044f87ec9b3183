# SPDX-License-Identifier: GPL-3.0-or-later
"""What one render worker pays when consecutive requests differ in their render settings.

Multi-fidelity MCMC (``--mcmc-scheme fast``) alternates cheap renders (128 px, 2 samples) and
full ones on the same workers. Side by side in one run, on one supervised worker, for the
first few library materials: every material at the cheap settings, then every one at the
full settings, then each one cheap and full in turn (a settings switch before every render).
Both settings keep the worker's thread count: a request with another thread count restarts
the Blender child (its task pool keeps the size it started with), which is measured as a
fourth arm: each material cheap on one thread, then cheap on every thread (against twice the
cheap arm). Rows go to stdout as JSON lines; the last is the summary.

    .venv/bin/python bench/settings_switch.py [--materials 6] [--rounds 2]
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

from matfarm.jobs.mcmc import cheap_settings  # noqa: E402
from matfarm.materials.library import entries  # noqa: E402
from matfarm.workers.protocol import RenderRequest  # noqa: E402
from matfarm.workers.settings import PRESETS  # noqa: E402
from matfarm.workers.supervisor import Supervisor, WorkerSettings  # noqa: E402


def _arm(sup: Supervisor, requests: list[tuple[str, object]]) -> dict[str, float]:
    start = time.perf_counter()
    render = 0.0
    for source, settings in requests:
        res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=source,
                                       settings=settings))
        assert res.jpeg, res.reason
        render += res.render_s
    return {"wall_s": round(time.perf_counter() - start, 3), "render_s": round(render, 3),
            "renders": len(requests)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--materials", type=int, default=6)
    ap.add_argument("--rounds", type=int, default=2)
    args = ap.parse_args()
    sources = [e.path.read_text(encoding="utf-8") for e in entries()[:args.materials]]
    full = PRESETS["default"].replace(threads=1)
    cheap = cheap_settings(full)
    sup = Supervisor(WorkerSettings(render=full))
    sup.start()
    rows = []
    try:
        for r in range(args.rounds):
            # the round before ended on another thread count: one untimed render puts the
            # child back on the job's, so the first timed cheap render does not restart it
            _arm(sup, [(sources[0], cheap)])
            row = {"round": r,
                   "cheap": _arm(sup, [(s, cheap) for s in sources]),
                   "full": _arm(sup, [(s, full) for s in sources]),
                   "alternating": _arm(sup, [(s, x) for s in sources for x in (cheap, full)]),
                   "thread_switch": _arm(sup, [(s, x) for s in sources
                                               for x in (cheap, cheap.replace(threads=0))])}
            alt = row["alternating"]["wall_s"] - row["cheap"]["wall_s"] - row["full"]["wall_s"]
            row["switch_s_per_render"] = round(alt / row["alternating"]["renders"], 3)
            thr = row["thread_switch"]["wall_s"] - 2 * row["cheap"]["wall_s"]
            row["thread_switch_extra_s_per_render"] = round(thr / row["thread_switch"]["renders"],
                                                            3)
            rows.append(row)
            print(json.dumps(row), flush=True)
    finally:
        sup.close()
    print(json.dumps({"summary": True, "materials": args.materials,
                      "switch_s_per_render": [r["switch_s_per_render"] for r in rows],
                      "thread_switch_extra_s_per_render":
                          [r["thread_switch_extra_s_per_render"] for r in rows]}))
    return 0


if __name__ == "__main__":
    sys.exit(main())

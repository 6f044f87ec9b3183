# SPDX-License-Identifier: GPL-3.0-or-later
"""GPU check for the render worker: Cycles on OptiX/CUDA and EEVEE, against Cycles on the CPU.

Run on a machine with an NVIDIA GPU (headless EGL for EEVEE); prints one JSON line per
(engine, program) with the render time, validity and the difference to the CPU render, then a
summary. Needs nothing downloaded.

    .venv/bin/python bench/gpu_render_check.py [--programs N]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.errors import WorkerError  # noqa: E402
from matfarm.workers.protocol import RenderRequest  # noqa: E402
from matfarm.workers.settings import RenderSettings  # noqa: E402
from matfarm.workers.supervisor import Supervisor, WorkerSettings  # noqa: E402
from tests.oracle.fidelity import compare  # noqa: E402

CONFIGS = {
    "cycles-cpu": RenderSettings(samples=16),
    "cycles-optix": RenderSettings(device="optix", samples=16),
    "cycles-cuda": RenderSettings(device="cuda", samples=16),
    "cycles-optix-64": RenderSettings(device="optix", samples=64),
    "eevee": RenderSettings(engine="eevee", samples=64),
}


def main() -> None:
    """Render a corpus subset under each configuration."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--programs", type=int, default=8)
    args = ap.parse_args()
    progs = sorted((ROOT / "tests/corpus/compat33").glob("*.py"))[: args.programs]
    cpu: dict[str, bytes] = {}
    summary = {}
    for name, settings in CONFIGS.items():
        times = []
        try:
            with Supervisor(WorkerSettings(render=settings)) as sup:
                sup.start()
                for p in progs:
                    req = RenderRequest(request_id=uuid.uuid4().hex, source=p.read_text(),
                                        settings=settings)
                    sup.render(req)  # warm-up (kernel/shader compilation)
                    res = sup.render(req)
                    row = {"config": name, "program": p.stem, "valid": res.valid,
                           "error": res.error_kind, "render_s": res.render_s,
                           "jpeg_bytes": res.jpeg_bytes}
                    if name == "cycles-cpu":
                        cpu[p.stem] = res.jpeg
                    elif res.jpeg and p.stem in cpu:
                        row.update(compare(cpu[p.stem], res.jpeg))
                    times.append(res.render_s)
                    print(json.dumps(row), flush=True)
        except WorkerError as err:
            print(json.dumps({"config": name, "unavailable": str(err)[:300]}), flush=True)
            continue
        summary[name] = statistics.median(times) if times else None
    print(json.dumps({"summary": True, "median_render_s": summary}))


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""How much MCMC lowers the loss of the selected candidate on real photos.

Runs the whole pipeline (library sampler, N/K sampling, MCMC with B proposals per step) on
each photo and prints the selected candidate's loss, the final loss and the relative
improvement, then the mean. The paper reports 21-28 % with 200 proposals and its style loss.

    .venv/bin/python bench/mcmc_photos.py PHOTO... [--iters 40] [--batch 2] [--n 8] [--k 4]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import statistics
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.cluster.connect import ClusterSettings, connect, disconnect  # noqa: E402
from matfarm.farm import FarmPlan, build_farm  # noqa: E402
from matfarm.jobs.models import JobSpec  # noqa: E402
from matfarm.jobs.run import run_job  # noqa: E402
from matfarm.settings import load_settings  # noqa: E402
from matfarm.workers.settings import RenderSettings  # noqa: E402


def main() -> None:
    """Run every photo and print the improvements."""
    ap = argparse.ArgumentParser()
    ap.add_argument("photos", nargs="+", type=Path)
    ap.add_argument("--iters", type=int, default=40)
    ap.add_argument("--batch", type=int, default=2)
    ap.add_argument("--n", type=int, default=8)
    ap.add_argument("--k", type=int, default=4)
    ap.add_argument("--metric", default="auto")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args()
    cpus = os.cpu_count() or 1
    connect(ClusterSettings(num_cpus=cpus, render_slots=cpus))
    settings = RenderSettings()  # every core: with B = 1 one such worker is fastest (BENCHMARKS)
    env = replace(load_settings(), cache_dir=str(Path(tempfile.gettempdir())
                                                 / "matfarm-bench-cache"))
    improvements = []
    for photo in args.photos:
        farm, _ = build_farm(env, FarmPlan(workers=args.workers, render=settings))
        spec = JobSpec(n=args.n, k=args.k, mcmc_iters=args.iters, mcmc_batch=args.batch,
                       metric=args.metric, seed=args.seed)
        with tempfile.TemporaryDirectory() as out:
            result = asyncio.run(run_job(photo, spec, farm, Path(out)))
        farm.pool.close()
        row = {"photo": photo.name, "metric": result.metric, "n": result.n, "k": result.k}
        if result.best is not None:
            row.update(selected_loss=result.best.selected_loss, final_loss=result.best.loss,
                       improvement=result.best.improvement,
                       accepted=sum(p.accepted for p in result.mcmc),
                       mcmc_s=result.timings.get("mcmc"))
            improvements.append(result.best.improvement)
        print(json.dumps(row), flush=True)  # noqa: T201
    disconnect()
    if improvements:
        print(json.dumps({"summary": {  # noqa: T201
            "photos": len(improvements), "mean_improvement": statistics.mean(improvements),
            "median_improvement": statistics.median(improvements),
            "min_improvement": min(improvements), "iters": args.iters, "batch": args.batch}}))


if __name__ == "__main__":
    main()

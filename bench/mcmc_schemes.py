# SPDX-License-Identifier: GPL-3.0-or-later
"""Time to equal quality: the paper's process model against matfarm's default MCMC.

For each photo, one start: matfarm's sampling stage (library sampler with colour fitting,
N/K as given, the paper's 50/20 by default) picks the candidate both arms refine. Then, side
by side in one run, the same metric and the same start:

* ``paper``: the paper's process model. Sampling: the same candidates, each rendered in a
  fresh Python+bpy process (``bench/farm.py``'s ``FreshProcessPool``), in order. MCMC: the
  ``paper`` scheme (Algorithm 1, the paper's proposals), ``--iters`` proposals, each a fresh
  process for parameter sampling plus one to render, and one more per accepted proposal for
  re-analysis, as the paper's ``param_search`` does;
* ``matfarm``: the persistent farm (one Ray render worker with every core), its sampling
  stage as timed above, then the default ``fast`` scheme with ``--iters`` full renders, stopped
  early once it has run as long as the paper arm's whole job.

Reported per photo: each arm's sampling and MCMC wall time and losses over time; the wall
time matfarm needs to reach the paper's final loss (sampling + MCMC, end to end) and the loss
matfarm has at the paper's wall time; the ratio paper wall / matfarm time-to-equal-loss (the
goal: >= 3). Rows go to stdout as JSON lines.

    .venv/bin/python bench/mcmc_schemes.py PHOTO... [--iters 200] [--n 50] [--k 20] \
        [--preset default|gpu]

On a GPU render node (``--preset gpu``: Cycles on OptiX) both arms render on the GPU; there the
launches are a larger share of a render and the ratio should be higher.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.farm import FreshProcessPool, _launch, _sampling  # noqa: E402
from matfarm.actors.pool import RayRenderPool  # noqa: E402
from matfarm.actors.scorer import LocalScorer  # noqa: E402
from matfarm.cluster.connect import ClusterSettings, connect, disconnect  # noqa: E402
from matfarm.jobs import events  # noqa: E402
from matfarm.jobs.colour_fit import fit_index  # noqa: E402
from matfarm.jobs.inputs import prepare_input  # noqa: E402
from matfarm.jobs.library_index import build_index  # noqa: E402
from matfarm.jobs.mcmc import AtSize, mcmc_stage  # noqa: E402
from matfarm.jobs.models import JobSpec  # noqa: E402
from matfarm.jobs.run import choose_metric  # noqa: E402
from matfarm.samplers.library import LibrarySampler  # noqa: E402
from matfarm.workers.settings import PRESETS, RenderSettings  # noqa: E402
from matfarm.workers.supervisor import WorkerSettings  # noqa: E402


class Deadline(Exception):
    """The matfarm arm has run as long as the paper arm."""


class Trace:
    """Best loss over wall time (seconds from the arm's start), from the progress events."""

    def __init__(self, offset: float, start_loss: float, deadline: float | None = None,
                 on_accept=None) -> None:
        self.t0 = time.monotonic()
        self.offset, self.deadline, self.on_accept = offset, deadline, on_accept
        self.points = [(offset, start_loss, 0, 0)]

    def __call__(self, event: events.Event) -> None:
        if not isinstance(event, events.Mcmc):
            return
        if self.on_accept is not None:
            for p in event.proposals:
                if p["accepted"]:
                    self.on_accept()
        now = self.offset + time.monotonic() - self.t0
        self.points.append((now, event.best_loss, event.done, event.considered))
        if self.deadline is not None and now >= self.deadline:
            raise Deadline

    def first_at_or_below(self, loss: float) -> float | None:
        return next((t for t, best, _, _ in self.points if best <= loss), None)

    def best_at(self, wall: float) -> float:
        return min(best for t, best, _, _ in self.points if t <= wall)


async def _refine(spec, graph, loss, jpeg, pool, scorer, settings, trace, cheap=None):
    try:
        return await mcmc_stage(spec, graph, loss, jpeg, pool, scorer, settings, trace, cheap)
    except Deadline:
        return None


def _photo(photo: Path, args, settings: RenderSettings, cache: Path) -> dict:
    target = prepare_input(photo)
    metric = choose_metric(args.metric)
    scorer = LocalScorer(metric, target)
    cheap = AtSize(scorer)
    spec = JobSpec(n=args.n, k=args.k, mcmc_iters=args.iters, seed=args.seed, metric=metric)
    pool = RayRenderPool(1, WorkerSettings(render=settings), render_threads=1)
    t = time.monotonic()
    index = asyncio.run(build_index(pool, scorer, cache))
    index_s = time.monotonic() - t
    t = time.monotonic()
    index, _ = asyncio.run(fit_index(index, min(spec.library_top, spec.n), target, pool))
    fit_s = time.monotonic() - t
    sampler = LibrarySampler(index, spec.library_top, spec.library_cross)
    farm_samp, farm_samp_s = asyncio.run(_sampling(pool, sampler, spec, target, scorer, settings))
    chosen = farm_samp.tried[farm_samp.selected]
    start_loss = chosen.record.loss
    fresh = FreshProcessPool(settings)
    paper_samp, paper_samp_s = asyncio.run(_sampling(fresh, sampler, spec, target, scorer,
                                                   settings))
    row = {"photo": photo.name, "metric": metric, "n": farm_samp.n, "k": farm_samp.k,
           "library_index_s": index_s, "colour_fit_s": fit_s,
           "matfarm_sampling_s": farm_samp_s + fit_s, "paper_sampling_s": paper_samp_s,
           "start_loss": start_loss, "paper_selected_loss":
           paper_samp.tried[paper_samp.selected].record.loss if paper_samp.selected is not None
           else None}
    print(json.dumps({"stage": "sampling", **row}), flush=True)  # noqa: T201
    paper_pool = FreshProcessPool(settings, extra=1)
    paper_trace = Trace(paper_samp_s, start_loss,
                        on_accept=lambda: _launch(chosen.source, settings, False))
    paper_spec = JobSpec(n=args.n, k=args.k, mcmc_iters=args.iters, seed=args.seed,
                         metric=metric, mcmc_scheme="paper")
    paper = asyncio.run(_refine(paper_spec, chosen.result.graph, start_loss,
                                chosen.result.jpeg, paper_pool, scorer, settings, paper_trace))
    paper_wall = paper_trace.points[-1][0]
    paper_final = paper.best_loss
    row.update(paper_mcmc_s=paper_wall - paper_samp_s, paper_wall_s=paper_wall,
               paper_final_loss=paper_final,
               paper_render_changed=sum(bool(p.render_changed) for p in paper.proposals),
               paper_proposals=len(paper.proposals),
               paper_accepted=sum(p.accepted for p in paper.proposals),
               paper_render_s=[p.render_s for p in paper.proposals])
    print(json.dumps({"stage": "paper", **row}), flush=True)  # noqa: T201
    offset = farm_samp_s + fit_s
    fast_trace = Trace(offset, start_loss, deadline=paper_wall)
    fast = asyncio.run(_refine(spec, chosen.result.graph, start_loss, chosen.result.jpeg, pool,
                               scorer, settings, fast_trace, cheap))
    pool.close()
    reach = fast_trace.first_at_or_below(paper_final)
    last = fast_trace.points[-1]
    row.update(matfarm_mcmc_s=last[0] - offset, matfarm_wall_s=last[0],
               matfarm_final_loss=last[1], matfarm_full_renders=last[2],
               matfarm_considered=last[3], matfarm_stopped_at_paper_wall=fast is None,
               matfarm_time_to_paper_loss_s=reach,
               matfarm_loss_at_paper_wall=fast_trace.best_at(paper_wall),
               ratio_paper_wall_to_matfarm_equal_loss=(paper_wall / reach) if reach else None)
    if fast is not None:
        promoted = [(p.cheap_loss, p.loss) for p in fast.proposals
                    if p.cheap_loss is not None and p.loss is not None]
        row.update(matfarm_render_changed=sum(bool(p.render_changed) for p in fast.proposals),
                   matfarm_accepted=sum(p.accepted for p in fast.proposals),
                   matfarm_full_render_s=[p.render_s for p in fast.proposals],
                   matfarm_screened={r: sum(s.reason == r for s in fast.screened)
                                     for r in ("invalid", "unchanged", "worse", "budget")},
                   cheap_full_pairs=promoted)
    row.update(paper_trace=paper_trace.points, matfarm_trace=fast_trace.points)
    print(json.dumps({"stage": "result", **row}), flush=True)  # noqa: T201
    return row


def main() -> None:
    """Both arms on every photo."""
    ap = argparse.ArgumentParser()
    ap.add_argument("photos", nargs="+", type=Path)
    ap.add_argument("--iters", type=int, default=200)
    ap.add_argument("--n", type=int, default=50)
    ap.add_argument("--k", type=int, default=20)
    ap.add_argument("--metric", default="auto")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--preset", default="default", choices=sorted(PRESETS),
                    help="render preset of both arms (gpu: on a GPU render node)")
    args = ap.parse_args()
    cpus = os.cpu_count() or 1
    connect(ClusterSettings(num_cpus=cpus, render_slots=cpus))
    settings = PRESETS[args.preset]
    cache = Path(tempfile.gettempdir()) / "matfarm-bench-cache"
    for photo in args.photos:
        _photo(photo, args, settings, cache)
    disconnect()


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""The farm against the paper's process model, side by side in one run on this machine.

Stages, each run the same way by every approach (same candidates, same proposals, same seeds):

* sampling: ``--n`` library-sampler candidates for the bundled example image, all validated;
* MCMC: ``--iters`` proposals from the selected candidate (C = 1).

Approaches:

* ``paper``: one fresh Python+bpy process per render (studio built, program run, rendered with
  every core), sequential; MCMC adds the paper's other launches: one per proposal for
  parameter sampling (``sample_params.py``: a process that builds the scene and runs the
  program) and one per accepted proposal for re-analysis (``analyze.py``);
* ``farm-1``: a Ray pool with one persistent worker rendering with every core, B = 1;
* ``farm-1x1``: one persistent worker with one render thread (one render slot), sampling only:
  the reference for the pool's scaling;
* ``farm-2x1``: one worker per core with one render thread each, sampling only;
* ``farm-2x1-b2``: the same pool, B = workers proposals per MCMC step (equal budget).

Workers with one thread each scale because each child's Blender task pool is sized for its
threads (``workers/child.py``); before that, a 1-thread render kept a second core spinning and
two such workers were no faster than one.

Prints one JSON line per (stage, approach) and a summary with the ratios.

    .venv/bin/python bench/farm.py [--n 12] [--iters 16] [--image examples/images/...]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.actors.pool import PoolStats, RayRenderPool  # noqa: E402
from matfarm.actors.scorer import LocalScorer  # noqa: E402
from matfarm.cluster.connect import ClusterSettings, connect, disconnect  # noqa: E402
from matfarm.jobs.inputs import prepare_input  # noqa: E402
from matfarm.jobs.library_index import build_index  # noqa: E402
from matfarm.jobs.mcmc import mcmc_stage  # noqa: E402
from matfarm.jobs.models import JobSpec  # noqa: E402
from matfarm.jobs.pipeline import sample_stage  # noqa: E402
from matfarm.samplers.base import SampleRequest  # noqa: E402
from matfarm.samplers.library import LibrarySampler  # noqa: E402
from matfarm.workers.protocol import RenderResult  # noqa: E402
from matfarm.workers.settings import RenderSettings  # noqa: E402
from matfarm.workers.supervisor import WorkerSettings  # noqa: E402
from matfarm.workers.validate import judge, strip_jpeg_comments  # noqa: E402

FRESH = textwrap.dedent("""
    import sys, json
    import bpy
    from matfarm.workers import settings as settings_mod, studio
    from matfarm.workers.execute import detect_dialect, execute_program
    settings = settings_mod.RenderSettings(**json.loads(sys.argv[1]))
    src, out = sys.argv[2], sys.argv[3]
    scene = studio.build_studio_scene(bpy, settings)
    mat = bpy.data.materials.new("Material")
    mat.node_tree.nodes.clear()
    plane = bpy.data.objects[studio.PLANE_NAME]
    plane.data.materials.clear(); plane.data.materials.append(mat)
    source = open(src).read()
    execute_program(mat, source, detect_dialect(source))
    if out != "-":
        scene.render.filepath = out
        bpy.ops.render.render(write_still=True)
""")


def _launch(source: str, settings: RenderSettings, render: bool) -> bytes:
    with tempfile.TemporaryDirectory() as tmp:
        script, prog, out = Path(tmp) / "fresh.py", Path(tmp) / "p.py", Path(tmp) / "r.jpg"
        script.write_text(FRESH)
        prog.write_text(source)
        subprocess.run([sys.executable, str(script), json.dumps(settings.to_dict()),
                        str(prog), str(out) if render else "-"],
                       capture_output=True, check=False, timeout=settings.timeout_s + 60)
        return out.read_bytes() if render and out.exists() else b""


class FreshProcessPool:
    """The paper's process model behind the pool interface: one launch per render, in order,
    plus ``extra`` launches without rendering before each (parameter sampling)."""

    def __init__(self, settings: RenderSettings, extra: int = 0) -> None:
        self.settings, self.extra = settings, extra
        self.queue: list = []
        self.stats = PoolStats()
        self.launches = 0

    @property
    def size(self) -> int:
        return 1

    def submit(self, tag, req) -> None:
        self.queue.append((tag, req))

    async def next(self):
        tag, req = self.queue.pop(0)
        for _ in range(self.extra):
            await asyncio.to_thread(_launch, req.source, self.settings, False)
            self.launches += 1
        t = time.perf_counter()
        raw = await asyncio.to_thread(_launch, req.source, self.settings, True)
        self.launches += 1
        jpeg = strip_jpeg_comments(raw) if raw else b""
        verdict = judge(jpeg) if jpeg else None
        valid = bool(verdict and verdict.valid)
        return tag, RenderResult(request_id=req.request_id, valid=valid, jpeg=jpeg,
                                 error_kind=None if valid else "degenerate",
                                 render_s=time.perf_counter() - t, graph=None)

    def cancel(self, tags) -> None:
        tags = set(tags)
        self.queue = [q for q in self.queue if q[0] not in tags]

    def pending(self) -> int:
        return len(self.queue)

    def close(self) -> None:
        pass


async def _sampling(pool, sampler, spec, target, scorer, settings):
    t = time.perf_counter()
    out = await sample_stage(spec, sampler, SampleRequest(image_jpeg=target, n=spec.n,
                                                          seed=spec.seed),
                             pool, scorer, settings)
    return out, time.perf_counter() - t


async def _mcmc(pool, spec, graph, loss, scorer, settings):
    t = time.perf_counter()
    out = await mcmc_stage(spec, graph, loss, b"", pool, scorer, settings)
    return out, time.perf_counter() - t


def main() -> None:  # noqa: PLR0915 - one straight measurement script
    """Run every stage with every approach."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=12)
    ap.add_argument("--iters", type=int, default=16)
    ap.add_argument("--samples", type=int, default=8)
    ap.add_argument("--image", type=Path, default=ROOT / "examples/images/brick_variant.jpg")
    ap.add_argument("--approaches", default=None,
                    help="comma-separated subset to run (default: all); --iters 0: no MCMC")
    args = ap.parse_args()
    cpus = os.cpu_count() or 1
    target = prepare_input(args.image)
    scorer = LocalScorer("texture-swd", target)
    connect(ClusterSettings(num_cpus=cpus, render_slots=cpus))
    cache = Path(tempfile.gettempdir()) / "matfarm-bench-cache"
    base = RenderSettings(samples=args.samples)
    warm = RayRenderPool(2, WorkerSettings(render=base), render_threads=1)
    index = asyncio.run(build_index(warm, scorer, cache))
    warm.close()
    sampler = LibrarySampler(index, top=5)
    spec = JobSpec(n=args.n, k=args.n, mcmc_iters=args.iters, seed=1)
    rows, start = {}, None
    # farm-1 first: its candidates carry graphs, and every approach refines that same start
    for name, workers, batch, threads, mcmc in _approaches(ap, args.approaches, cpus):
        settings = base.replace(threads=threads)
        pools = _pools(workers, settings, threads)
        samp, samp_s = asyncio.run(_sampling(pools[0], sampler, spec, target, scorer, settings))
        if start is None:
            start = samp
        chosen = start.tried[start.selected] if start.selected is not None else None
        row = {"stage": "sampling", "approach": name, "candidates": samp.n, "valid": samp.k,
               "wall_s": samp_s, "sampler_s": samp.sampler_s, "render_s_sum": samp.render_s,
               "workers": workers or 1}
        print(json.dumps(row), flush=True)  # noqa: T201
        rows[("sampling", name)] = row
        if mcmc and args.iters and chosen is not None and chosen.result.graph is not None:
            mspec = JobSpec(n=args.n, k=args.n, mcmc_iters=args.iters, mcmc_batch=batch, seed=1)
            row = {"approach": name, "batch": batch, "workers": workers or 1,
                   **_mcmc_row(pools[1], mspec, chosen, scorer, settings, workers is None)}
            print(json.dumps(row), flush=True)  # noqa: T201
            rows[("mcmc", name)] = row
        for p in set(pools):
            p.close()
    disconnect()
    summary = _summary(rows, cpus)
    print(json.dumps({"summary": summary, "cpus": cpus, "samples": args.samples,  # noqa: T201
                      "n": args.n, "iters": args.iters}), flush=True)


def _approaches(ap: argparse.ArgumentParser, subset: str | None, cpus: int) -> list[tuple]:
    """(name, workers or None for the paper's process per render, MCMC batch, render threads,
    whether to run MCMC) for each approach, or the ``--approaches`` subset of them."""
    approaches = [("farm-1", 1, 1, 0, True), ("paper", None, 1, 0, True),
                  ("farm-1x1", 1, 1, 1, False), (f"farm-{cpus}x1", cpus, 1, 1, False),
                  (f"farm-{cpus}x1-b{cpus}", cpus, cpus, 1, True)]
    if not subset:
        return approaches
    wanted = subset.split(",")
    unknown = set(wanted) - {a[0] for a in approaches}
    if unknown:
        ap.error(f"unknown approaches {sorted(unknown)}; known: {[a[0] for a in approaches]}")
    return [a for a in approaches if a[0] in wanted]


def _pools(workers: int | None, settings: RenderSettings, threads: int) -> tuple:
    """The sampling and the MCMC pool of one approach (one Ray pool for both on the farm)."""
    if workers is None:
        return FreshProcessPool(settings), FreshProcessPool(settings, extra=1)
    pool = RayRenderPool(workers, WorkerSettings(render=settings), render_threads=max(threads, 1))
    return pool, pool


def _mcmc_row(pool, spec, chosen, scorer, settings, paper: bool) -> dict:
    """MCMC from the chosen candidate; for the paper's approach its wall time includes the
    re-analysis of each accepted proposal."""
    ref, mc_s = asyncio.run(_mcmc(pool, spec, chosen.result.graph, chosen.record.loss,
                                  scorer, settings))
    extra_s = 0.0
    if paper:
        t = time.perf_counter()
        for p in ref.proposals:
            if p.accepted:
                _launch(chosen.source, settings, False)
        extra_s = time.perf_counter() - t
    return {"stage": "mcmc", "proposals": len(ref.proposals), "wall_s": mc_s + extra_s,
            "start_loss": chosen.record.loss, "final_loss": ref.best_loss,
            "accepted": sum(p.accepted for p in ref.proposals)}


def _summary(rows: dict, cpus: int) -> dict:
    """Ratios between the approaches."""
    wall = {key: row["wall_s"] for key, row in rows.items()}
    many, batched = f"farm-{cpus}x1", f"farm-{cpus}x1-b{cpus}"
    summary = {}
    for stage in ("sampling", "mcmc"):
        for name in ("farm-1", "farm-1x1", many, batched):
            if (stage, "paper") in wall and (stage, name) in wall:
                summary[f"{stage}_paper_over_{name}"] = wall[stage, "paper"] / wall[stage, name]
    try:
        summary[f"sampling_{cpus}x1_over_1x1"] = wall["sampling", "farm-1x1"] / wall[
            "sampling", many]
        summary[f"sampling_{cpus}x1_over_1_all_cores"] = wall["sampling", "farm-1"] / wall[
            "sampling", many]
        summary[f"mcmc_b{cpus}_over_farm1_b1"] = wall["mcmc", "farm-1"] / wall["mcmc", batched]
        paper = wall["sampling", "paper"] + wall["mcmc", "paper"]
        summary["end_to_end_paper_over_farm1"] = paper / (
            wall["sampling", "farm-1"] + wall["mcmc", "farm-1"])
        summary[f"end_to_end_paper_over_farm_{cpus}x1_b{cpus}"] = paper / (
            wall["sampling", many] + wall["mcmc", batched])
        s2 = rows["sampling", many]
        summary["sampling_overlap_wall_over_max_part"] = s2["wall_s"] / max(
            s2["sampler_s"], s2["render_s_sum"] / cpus)
    except KeyError:
        pass
    return summary


if __name__ == "__main__":
    main()

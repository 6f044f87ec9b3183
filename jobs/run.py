# SPDX-License-Identifier: GPL-3.0-or-later
"""Run a whole job on a farm (a render pool and a scorer factory) and write its outputs.

Output directory: ``input.jpg`` (the input as the pipeline saw it, 512x512), ``result.json``
(:class:`~matfarm.jobs.models.JobResult`, docs/result-schema.md), ``best.py`` (named dialect),
``best_vlmaterial.py``, ``best.jpg``, ``best.blend`` (the material marked as an asset with our
render as its preview) and ``candidates/`` (every counted candidate's program and render).
"""

from __future__ import annotations

import asyncio
import functools
import time
import uuid
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import msgspec

from matfarm import __version__
from matfarm.actors.pool import RenderPool
from matfarm.jobs import events
from matfarm.jobs.budget import RenderBudget
from matfarm.jobs.budget import report as budget_report
from matfarm.jobs.colour_fit import fit_index
from matfarm.jobs.events import Progress
from matfarm.jobs.farm import Farm
from matfarm.jobs.inputs import PreparedInput, RunOutputs
from matfarm.jobs.library_index import build_index
from matfarm.jobs.mcmc import AtSize, Refinement, mcmc_stage
from matfarm.jobs.models import Best, FitRecord, JobResult, JobSpec
from matfarm.jobs.outputs import RunFolder, candidate_index
from matfarm.jobs.pipeline import Sampling, Tried, sample_stage
from matfarm.materials.transpile import to_named, write_program
from matfarm.samplers.base import SampleRequest
from matfarm.samplers.library import LibrarySampler
from matfarm.samplers.registry import model_factory
from matfarm.workers.protocol import AssetInfo, RenderRequest
from matfarm.workers.settings import RenderSettings


def choose_metric(name: str, cfg: Any = None) -> str:
    """``auto`` -> ``style`` when its VGG19 weights are present, else ``appearance``."""
    from matfarm.scoring import choose_metric as choose

    return choose(name, cfg)


async def run_job(image: Path | PreparedInput, spec: JobSpec, farm: Farm, out: Path,
                  progress: Progress = events.quiet) -> JobResult:
    """Run the pipeline on ``image`` (a path or a prepared input) and write the output
    directory ``out``; its result (:func:`run_pipeline` also gives the outputs)."""
    return (await run_pipeline(image, spec, farm, out, progress)).result


@dataclass(frozen=True)
class Run:
    """A finished run: its result (``result.json``) and the outputs it produced."""

    result: JobResult
    outputs: RunOutputs


async def run_pipeline(image: Path | PreparedInput, spec: JobSpec, farm: Farm, out: Path,
                       progress: Progress = events.quiet) -> Run:
    """Run the pipeline on ``image`` (a path, or an input the caller prepared once) and
    write the output directory ``out``; the result and the images and program it wrote."""
    spec.check()
    if farm.render_budget_s and not isinstance(farm.pool, RenderBudget):
        farm = replace(farm, pool=RenderBudget(farm.pool, farm.render_budget_s, lambda u, b:
                                               progress(events.Budget(used_s=round(u, 3),
                                                                      budget_s=b))))
    t_start = time.monotonic()
    if not isinstance(image, PreparedInput):
        image = await asyncio.to_thread(PreparedInput.of, image)
    target = image.jpeg
    out.mkdir(parents=True, exist_ok=True)
    RunFolder(out).input.write_bytes(target)
    settings = farm.settings_for(spec.preset)
    metric = choose_metric(spec.metric, farm.scoring())
    scorer = await _make_scorer(farm, metric, target)
    try:
        return await _run(image.path, spec, farm, out, progress, target, settings, scorer,
                          t_start)
    finally:
        _close(scorer)


def _close(scorer: Any) -> None:
    if hasattr(scorer, "close"):
        scorer.close()


async def _make_scorer(farm: Farm, metric: str, target: bytes) -> Any:
    """The job's scorer, made off the event loop (placing a scorer actor can wait for a free
    scorer slot while other jobs go on); one made after the job was cancelled is closed."""
    making = asyncio.ensure_future(asyncio.to_thread(farm.make_scorer, metric, target))
    try:
        return await asyncio.shield(making)
    except asyncio.CancelledError:
        making.add_done_callback(
            lambda f: None if f.cancelled() or f.exception() else _close(f.result()))
        raise


async def _run(image: Path, spec: JobSpec, farm: Farm, out: Path, progress: Progress,
               target: bytes, settings: RenderSettings, scorer: Any,
               t_start: float) -> Run:
    timings: dict[str, float] = {}
    fits: list[FitRecord] = []
    t0 = time.monotonic()
    if spec.sampler == "library":
        progress(events.LibraryIndex(state="start"))
        index = await build_index(farm.pool, scorer, farm.cache_dir, settings.threads)
        timings["library_index"] = time.monotonic() - t0
        if spec.colour_fit:
            t0 = time.monotonic()
            progress(events.ColourFit(state="start"))
            index, fits = await fit_index(index, min(spec.library_top, spec.n), target,
                                          farm.pool, settings.threads)
            timings["colour_fit"] = time.monotonic() - t0
        factory, options = functools.partial(LibrarySampler, index, spec.library_top,
                                             spec.library_cross), {}
    else:
        factory, options = model_factory(spec.model_choice(), farm.process_settings(),
                                         farm.gpus, farm.resources)
    t0 = time.monotonic()
    progress(events.SamplerStart(state="start", sampler=spec.sampler))
    sampler = farm.make_sampler(factory, options) if farm.make_sampler else factory()
    timings["sampler_start"] = time.monotonic() - t0
    try:
        files = RunFolder(out)
        files.candidates.mkdir(exist_ok=True)
        sampling = await sample_stage(spec, sampler, SampleRequest(image_jpeg=target, n=spec.n,
                                                                   seed=spec.seed),
                                      farm.pool, scorer, settings, progress,
                                      functools.partial(_write_candidate, files))
    finally:
        if hasattr(sampler, "close"):
            sampler.close()
    timings["sampling"] = sampling.wall_s
    timings["sampling_sampler"] = sampling.sampler_s
    timings["sampling_render"] = sampling.render_s
    refinement = Refinement()
    best = None
    outputs = RunOutputs(input_jpeg=target)
    if sampling.selected is not None:
        chosen = sampling.tried[sampling.selected]
        if spec.mcmc_iters:
            refinement = await _refine(spec, chosen, farm, scorer, settings, progress)
            timings["mcmc"] = refinement.wall_s
        t0 = time.monotonic()
        best, outputs = await _write_best(out, chosen, refinement, farm.pool, settings,
                                          outputs)
        timings["export"] = time.monotonic() - t0
    _write_candidates(out, sampling)
    if spec.export_top and sampling.selected is not None:
        await _export_top(out, sampling, spec.export_top, farm.pool, settings)
    timings["total"] = time.monotonic() - t_start
    result = JobResult(input=str(image), spec=spec, metric=scorer.name,
                       render_settings=settings.to_dict(), n=sampling.n, k=sampling.k,
                       correctness=sampling.correctness,
                       candidates=[t.record for t in sampling.tried],
                       selected=sampling.selected, mcmc=refinement.proposals, best=best,
                       timings=timings, workers=farm.pool.size, matfarm_version=__version__,
                       colour_fits=fits, mcmc_screened=refinement.screened,
                       mcmc_stats=refinement.stats() if spec.mcmc_iters and best else None,
                       **_budget_fields(farm.pool))
    RunFolder(out).result.write_bytes(msgspec.json.format(msgspec.json.encode(result)) + b"\n")
    return Run(result, outputs)


async def _refine(spec: JobSpec, chosen: Tried, farm: Farm, scorer: Any,
                  settings: RenderSettings, progress: Progress) -> Refinement:
    """MCMC from the selected candidate (the ``fast`` scheme's cheap renders scored by the
    same scorer against the input at the cheap size)."""
    return await mcmc_stage(spec, chosen.result.graph, chosen.record.loss, chosen.result.jpeg,
                            farm.pool, scorer, settings, progress, AtSize(scorer))


async def _write_best(out: Path, chosen: Any, refinement: Refinement, pool: RenderPool,
                      settings: RenderSettings, outputs: RunOutputs) -> tuple[Best, RunOutputs]:
    improved = refinement.best_graph is not None and refinement.best_origin.startswith("mcmc")
    graph = refinement.best_graph if improved else chosen.result.graph
    loss = refinement.best_loss if improved else chosen.record.loss
    jpeg = refinement.best_jpeg if improved else chosen.result.jpeg
    named = to_named(graph)
    program33 = None if improved else chosen.result.program_graph
    vl_text, notes = write_program(graph, "vlmaterial", program33)
    files = RunFolder(out)
    files.best_program.write_text(named, encoding="utf-8")
    files.best_program_33.write_text(vl_text, encoding="utf-8")
    files.best_render.write_bytes(jpeg)
    origin = refinement.best_origin if improved else f"candidate:{chosen.record.index}"
    pool.submit(("export", 0), _export_request(named, "matfarm material", f"{origin},"
                                               f" loss {loss:.6g}", settings))
    _, res = await pool.next()
    if res.blend:
        files.best_blend.write_bytes(res.blend)
    selected = chosen.record.loss
    best = Best(loss=loss, origin=origin, selected_loss=selected,
                improvement=(1.0 - loss / selected) if selected else 0.0,
                vlmaterial_approximations=notes)
    return best, replace(outputs, selected_jpeg=chosen.result.jpeg, best_jpeg=jpeg,
                         best_program=named)


def _export_request(source: str, name: str, about: str,
                    settings: RenderSettings) -> RenderRequest:
    """Export ``source`` as a ``.blend`` whose material is an asset named ``name``, tagged
    ``matfarm``, described as ``matfarm <version>: <about>``."""
    asset = AssetInfo(name=name, description=f"matfarm {__version__}: {about}",
                      tags=("matfarm",))
    return RenderRequest(request_id=uuid.uuid4().hex, source=source, name=name,
                         settings=settings, export_blend=True, asset=asset)


def _budget_fields(pool: RenderPool) -> dict[str, Any]:
    """``stopped``, ``render_budget_s`` and ``render_used_s`` for a budgeted pool."""
    fields = budget_report(pool)
    if not fields:
        return {}
    return {"stopped": "render_budget" if pool.exhausted else None, **fields}


async def _export_top(out: Path, sampling: Sampling, count: int, pool: RenderPool,
                      settings: RenderSettings) -> None:
    """``candidates/cand_NNN.blend`` for the ``count`` best valid candidates after the
    selected one (lowest loss first), each material marked as an asset like ``best.blend``."""
    ranked = sorted((t for t in sampling.tried if t.record.valid and t.record.loss is not None
                     and t.record.index != sampling.selected),
                    key=lambda t: (t.record.loss, t.record.index))[:count]
    for t in ranked:
        r = t.record
        pool.submit(("export", r.index), _export_request(
            to_named(t.result.graph), f"matfarm candidate {r.index}",
            f"candidate:{r.index} ({r.origin}), loss {r.loss:.6g}", settings))
    for _ in ranked:
        (_, index), res = await pool.next()
        if res.blend:
            RunFolder(out).candidate(index, ".blend").write_bytes(res.blend)


def _write_candidate(files: RunFolder, t: Tried) -> None:
    """One finished candidate's program, render and response (as soon as it finishes)."""
    i = t.record.index
    files.candidate(i, ".py").write_text(t.source, encoding="utf-8")
    if t.result.jpeg:
        files.candidate(i, ".jpg").write_bytes(t.result.jpeg)
    if t.response is not None:
        files.candidate(i, "_response.txt").write_text(t.response, encoding="utf-8")


def _write_candidates(out: Path, sampling: Sampling) -> None:
    """Keep exactly the counted candidates' files (surplus ones rendered past n go)."""
    files = RunFolder(out)
    files.candidates.mkdir(exist_ok=True)
    for path in files.candidate_files():
        if candidate_index(path.name) >= sampling.n:
            path.unlink()
    for t in sampling.tried:
        _write_candidate(files, t)

# SPDX-License-Identifier: GPL-3.0-or-later
"""The composition root: the one place a farm (and the service's runner) is assembled.

Every command (``run``, ``eval``, ``library build``, ``augment``, ``runner``/``serve``), the
batches and ``bench/`` build what they run on here, from the process :class:`Settings`
(read once by the entry point) and a :class:`FarmPlan` (what the command line asked for).
Below this module nothing reads the settings from the environment, and ``api/`` reaches the
render pools, the cluster and the scorers only through what is built here.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

from matfarm.settings import Settings

if TYPE_CHECKING:
    from matfarm.api.runner import Runner
    from matfarm.jobs.farm import Farm
    from matfarm.jobs.store import JobStore
    from matfarm.workers.settings import RenderSettings


@dataclass(frozen=True)
class FarmPlan:
    """What a command asks of its farm."""

    workers: int | None = None
    """Render workers; ``None``: as many as the CPUs allow (``cluster.resources``)."""
    local: bool = False
    """Render in child processes of this one, without Ray."""
    jobs: int = 1
    """Jobs at once (each needs a scorer slot)."""
    render: RenderSettings | None = None
    """Render with these settings (their threads replaced by the plan's) whatever a job's
    preset says; ``None``: each job's preset (the service)."""
    sampler_replicas: int | None = None
    """Sampler replicas on Ray; ``None``: ``MATFARM_SAMPLER_REPLICAS``."""


Stop = Callable[[], None] | None
"""What ends the farm's Ray connection (``None`` when there is nothing to end); the caller
also closes ``farm.pool``."""


def build_farm(settings: Settings, plan: FarmPlan) -> tuple[Farm, Stop]:
    """The farm of one command: an in-process pool (``plan.local``) or a Ray pool on the
    embedded (or ``MATFARM_RAY_ADDRESS``) cluster, scorers and samplers to match."""
    from matfarm.actors.pool import LocalRenderPool, RayRenderPool
    from matfarm.actors.scorer import LocalScorer
    from matfarm.cluster.resources import worker_plan
    from matfarm.jobs.farm import Farm
    from matfarm.scoring.config import ScoringConfig
    from matfarm.workers.supervisor import WorkerSettings

    scoring = ScoringConfig.from_settings(settings)
    workers, threads = worker_plan(os.cpu_count() or 1, plan.workers)
    render = plan.render.replace(threads=threads) if plan.render is not None else None
    wsettings = WorkerSettings.from_settings(settings, render)
    cache = Path(settings.cache_dir).expanduser()
    if plan.local:
        import torch

        return Farm(LocalRenderPool(workers, wsettings),
                    lambda m, t: LocalScorer(m, t, scoring), cache, render, settings=settings,
                    gpus=torch.cuda.is_available(), threads=threads), None
    from matfarm.cluster.connect import ClusterSettings, connect, disconnect

    info = connect(ClusterSettings(address=settings.ray_address, render_slots=workers,
                                   scorer_slots=plan.jobs + 1))
    pool = RayRenderPool(workers, wsettings, render_threads=threads)
    return _ray_farm(pool, settings, info.resources, threads, render,
                     plan.sampler_replicas), disconnect if info.started else None


def _ray_farm(pool: object, settings: Settings, resources: dict[str, float], threads: int,
              render: RenderSettings | None = None, replicas: int | None = None) -> Farm:
    """A farm on Ray: scorer actors, sampler replicas (``replicas``, else the settings')."""
    from matfarm.actors.sampler import SamplerPool
    from matfarm.actors.scorer import RayScorer
    from matfarm.jobs.farm import Farm
    from matfarm.scoring.config import ScoringConfig

    scoring = ScoringConfig.from_settings(settings)
    replicas = replicas or settings.sampler_replicas
    return Farm(pool, lambda m, t: RayScorer(m, t, scoring), Path(settings.cache_dir).expanduser(),
                render, make_sampler=lambda f, o: SamplerPool(f, replicas, o), settings=settings,
                gpus=resources.get("GPU", 0) > 0, resources=resources, threads=threads)


def build_runner(settings: Settings, store: JobStore, plan: FarmPlan,
                 runner_id: str | None = None) -> Runner:
    """The service's runner: one shared Ray render pool (the store's pool target, else
    ``plan.workers``) that every job of ``plan.jobs`` at once takes a view of."""
    from matfarm.actors.pool import RayRenderPool
    from matfarm.actors.shared import SharedPool
    from matfarm.api.runner import Runner
    from matfarm.cluster.connect import ClusterSettings, connect
    from matfarm.cluster.resources import worker_plan
    from matfarm.workers.isolation import resolve as resolve_isolation
    from matfarm.workers.settings import RenderSettings
    from matfarm.workers.supervisor import WorkerSettings

    workers, threads = worker_plan(os.cpu_count() or 1, plan.workers)
    workers = store.pool_target() or workers
    info = connect(ClusterSettings(address=settings.ray_address, render_slots=max(workers, 64),
                                   scorer_slots=plan.jobs + 1))
    wsettings = WorkerSettings.from_settings(settings, RenderSettings(threads=threads))
    # An embedded Ray runs the workers here: resolve once ("auto" becomes what this machine
    # can do; strict that cannot run stops the runner). On a cluster each worker resolves the
    # mode on its own node (a strict worker that cannot isolate fails to start), and the
    # heartbeat shows what the render results report.
    if settings.ray_address is None:
        wsettings = replace(wsettings, isolation=resolve_isolation(settings.isolation))
    # One CPU reserved per worker, so operators can grow the pool to the cluster's CPUs.
    shared = SharedPool(RayRenderPool(workers, wsettings, render_threads=1))

    def make_farm(pool: object) -> Farm:
        return _ray_farm(pool, settings, info.resources, threads)

    return Runner(store, shared, make_farm, plan.jobs, runner_id,
                  isolation=wsettings.isolation, render_budget_s=settings.job_render_budget_s,
                  batch_budget_s=settings.batch_render_budget_s)

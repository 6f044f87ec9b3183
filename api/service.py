# SPDX-License-Identifier: GPL-3.0-or-later
"""Wiring the service together: the local Redis, the store, the runner's farm."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from matfarm.api.localredis import local_redis
from matfarm.jobs.store import JobStore, connect_redis


@dataclass(frozen=True)
class Paths:
    """Where the service keeps its files."""

    root: Path

    @property
    def artifacts(self) -> Path:
        return self.root / "artifacts"

    @property
    def redis(self) -> Path:
        return self.root / "redis"


@contextlib.contextmanager
def service_store(env: Any, own: bool = False, command: str = "matfarm") -> Iterator[JobStore]:
    """The job store on ``MATFARM_REDIS_URL`` or, when none is set, on the data folder's local
    Redis (``api.localredis``): the running owner's, or one started (and stopped after) for
    this process; ``own`` (``matfarm serve``) refuses a data folder another process owns."""
    if env.redis_url is not None:
        yield open_store(env, env.redis_url)
        return
    with local_redis(Paths(Path(env.data_dir).expanduser()).redis, own, command) as url:
        yield open_store(env, url)


def open_store(env: Any, url: str) -> JobStore:
    """The job store on the Redis at ``url`` (``redis://``, ``rediss://`` or ``unix://``)."""
    paths = Paths(Path(env.data_dir).expanduser())
    return JobStore(connect_redis(url), paths.artifacts, reclaim_ms=env.reclaim_ms,
                    user_jobs=env.user_jobs)


def build_runner(env: Any, store: JobStore, workers: int | None, max_jobs: int,
                 runner_id: str | None = None) -> Any:
    """A runner on an embedded (or ``MATFARM_RAY_ADDRESS``) Ray with one shared pool."""
    import os

    from matfarm.actors.pool import RayRenderPool
    from matfarm.actors.sampler import SamplerPool
    from matfarm.actors.scorer import RayScorer
    from matfarm.actors.shared import SharedPool
    from matfarm.api.runner import Runner
    from matfarm.cluster.connect import ClusterSettings, connect
    from matfarm.cluster.resources import worker_plan
    from matfarm.jobs.run import Farm
    from matfarm.scoring.config import ScoringConfig
    from matfarm.workers.isolation import resolve as resolve_isolation
    from matfarm.workers.studio import RenderSettings
    from matfarm.workers.supervisor import WorkerSettings

    workers, threads = worker_plan(os.cpu_count() or 1, workers)
    target = store.pool_target()
    workers = target or workers
    info = connect(ClusterSettings(address=env.ray_address, render_slots=max(workers, 64),
                                   scorer_slots=max_jobs + 1))
    wsettings = WorkerSettings.from_settings(env, RenderSettings(threads=threads))
    # An embedded Ray runs the workers here: resolve once ("auto" becomes what this machine
    # can do; strict that cannot run stops the runner). On a cluster each worker resolves the
    # mode on its own node (a strict worker that cannot isolate fails to start), and the
    # heartbeat shows what the render results report.
    if env.ray_address is None:
        wsettings = replace(wsettings, isolation=resolve_isolation(env.isolation))
    # One CPU reserved per worker, so operators can grow the pool to the cluster's CPUs.
    shared = SharedPool(RayRenderPool(workers, wsettings, render_threads=1))
    cache = Path(env.cache_dir).expanduser()
    gpus = info.resources.get("GPU", 0) > 0

    scoring = ScoringConfig.from_settings(env)

    def make_farm(pool: Any) -> Farm:
        return Farm(pool, lambda m, t: RayScorer(m, t, scoring), cache, None,
                    make_sampler=lambda f, o: SamplerPool(f, env.sampler_replicas, o),
                    settings=env, gpus=gpus, threads=threads, resources=info.resources)

    return Runner(store, shared, make_farm, max_jobs, runner_id,
                  isolation=wsettings.isolation, render_budget_s=env.job_render_budget_s,
                  batch_budget_s=env.batch_render_budget_s)

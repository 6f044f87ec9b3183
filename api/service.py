# SPDX-License-Identifier: GPL-3.0-or-later
"""Wiring the service together: the local Redis, the store, the runner's farm."""

from __future__ import annotations

import contextlib
import shutil
import socket
import subprocess
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from matfarm.errors import ConfigError
from matfarm.jobs.store import JobStore, connect_redis

LOCAL_PORT = 6390
"""Port of the Redis ``matfarm serve`` starts when no ``MATFARM_REDIS_URL`` is set."""


def local_url() -> str:
    """The URL of the locally managed Redis."""
    return f"redis://127.0.0.1:{LOCAL_PORT}/0"


def redis_url(env: Any) -> str:
    """The configured Redis URL, or the local one."""
    return env.redis_url or local_url()


def _reachable(port: int) -> bool:
    with socket.socket() as s:
        s.settimeout(0.5)
        return s.connect_ex(("127.0.0.1", port)) == 0


def start_local_redis(data_dir: Path, port: int = LOCAL_PORT) -> subprocess.Popen | None:
    """Start ``redis-server`` (AOF on, every write synced) unless one already listens."""
    if _reachable(port):
        return None
    binary = shutil.which("redis-server")
    if binary is None:
        raise ConfigError("redis-server is not installed (apt-get install redis-server), and"
                          " MATFARM_REDIS_URL is not set")
    data_dir.mkdir(parents=True, exist_ok=True)
    proc = subprocess.Popen([binary, "--port", str(port), "--bind", "127.0.0.1",
                             "--dir", str(data_dir), "--appendonly", "yes",
                             "--appendfsync", "always", "--save", "",
                             "--protected-mode", "yes"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(100):
        if _reachable(port):
            return proc
        if proc.poll() is not None:
            break
        time.sleep(0.1)
    raise ConfigError(f"redis-server did not start on port {port}")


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
def service_store(env: Any) -> Iterator[JobStore]:
    """The job store, with a local Redis started (and stopped after) when none is set."""
    proc = None
    if env.redis_url is None:
        proc = start_local_redis(Paths(Path(env.data_dir).expanduser()).redis)
    try:
        yield open_store(env)
    finally:
        if proc is not None:
            proc.terminate()
            proc.wait(timeout=30)


def open_store(env: Any) -> JobStore:
    """The job store for these settings."""
    paths = Paths(Path(env.data_dir).expanduser())
    return JobStore(connect_redis(redis_url(env)), paths.artifacts, reclaim_ms=env.reclaim_ms)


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
    from matfarm.workers.studio import RenderSettings
    from matfarm.workers.supervisor import WorkerSettings

    workers, threads = worker_plan(os.cpu_count() or 1, workers)
    target = store.pool_target()
    workers = target or workers
    info = connect(ClusterSettings(address=env.ray_address, render_slots=max(workers, 64),
                                   scorer_slots=max_jobs + 1))
    wsettings = WorkerSettings.from_settings(env, RenderSettings(threads=threads))
    # One CPU reserved per worker, so operators can grow the pool to the cluster's CPUs.
    shared = SharedPool(RayRenderPool(workers, wsettings, render_threads=1))
    cache = Path(env.cache_dir).expanduser()
    gpus = info.resources.get("GPU", 0) > 0

    scoring = ScoringConfig.from_settings(env)

    def make_farm(pool: Any) -> Farm:
        return Farm(pool, lambda m, t: RayScorer(m, t, scoring), cache, None,
                    make_sampler=lambda f, o: SamplerPool(f, env.sampler_replicas, o),
                    settings=env, gpus=gpus, threads=threads, resources=info.resources)

    return Runner(store, shared, make_farm, max_jobs, runner_id)

# SPDX-License-Identifier: GPL-3.0-or-later
"""Wiring the service together: the local Redis, the store, the runner's farm."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from dataclasses import dataclass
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

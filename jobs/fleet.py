# SPDX-License-Identifier: GPL-3.0-or-later
"""Runner heartbeats, the render-pool size operators ask for and the pools' autoscaling
bounds: the fleet part of :class:`~matfarm.jobs.store.JobStore`. The bounds are the
autoscaling policy's ``AutoscaleConfig`` for one of its ``POOLS`` (``cluster.autoscale``), which
this module's API takes and returns, so the service reaches them here."""

from __future__ import annotations

import json
from typing import Any

from matfarm.cluster.autoscale import MAX_WORKERS, POOLS, AutoscaleConfig
from matfarm.errors import InputError
from matfarm.jobs import keys

AUTOSCALE_TIMES = ("up_cooldown_s", "down_cooldown_s", "idle_s", "target_wait_s")


class Fleet:
    """The runners and their pool on the Redis client ``r``."""

    r: Any

    def heartbeat(self, runner_id: str, info: dict[str, Any], ttl_s: int = 15) -> None:
        """A runner is alive (``info``: pool size, busy workers, jobs)."""
        self.r.set(keys.runner(runner_id), json.dumps(info), ex=ttl_s)

    def runners(self) -> list[dict[str, Any]]:
        """Live runners' heartbeats."""
        out = []
        for key in self.r.scan_iter(keys.runners_pattern()):
            raw = self.r.get(key)
            if raw:
                out.append({"id": key.decode().rsplit(":", 1)[1], **json.loads(raw)})
        return out

    def set_pool_target(self, workers: int) -> None:
        """Ask the runners for this many render workers."""
        self.r.set(keys.pool_target(), str(workers))

    def pool_target(self) -> int | None:
        """The render-pool size operators asked for, if any."""
        raw = self.r.get(keys.pool_target())
        return int(raw) if raw else None

    def set_autoscale(self, pool: str, cfg: AutoscaleConfig) -> None:
        """Store a pool's autoscaling bounds and pace (an ``AutoscaleConfig``, checked)."""
        from dataclasses import asdict

        if pool not in POOLS:
            raise InputError(f"pool must be one of {', '.join(POOLS)}")
        if not 1 <= cfg.min_workers <= cfg.max_workers <= MAX_WORKERS:
            raise InputError(f"autoscaling needs 1 <= min <= max <= {MAX_WORKERS}")
        if not all(0 <= getattr(cfg, f) <= 86400 for f in AUTOSCALE_TIMES) or \
                not 1 <= cfg.down_step <= MAX_WORKERS:
            raise InputError("cooldowns are 0..86400 s and down_step 1..1024")
        self.r.hset(keys.autoscale(pool), mapping={k: json.dumps(v)
                                                   for k, v in asdict(cfg).items()})

    def autoscale(self, pool: str) -> AutoscaleConfig | None:
        """A pool's ``AutoscaleConfig``, or None when none was set."""
        if pool not in POOLS:
            return None
        raw = self.r.hgetall(keys.autoscale(pool))
        if not raw:
            return None
        known = AutoscaleConfig.__dataclass_fields__
        return AutoscaleConfig(**{k.decode(): json.loads(v) for k, v in raw.items()
                                  if k.decode() in known})

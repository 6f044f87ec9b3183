# SPDX-License-Identifier: GPL-3.0-or-later
"""A runner's render pool scaled by the autoscaling policy (``cluster.autoscale``).

The policy decides a size from the load (workers, busy ones, renders and jobs waiting, the
latest render times); :class:`PoolScaler` measures that load on a runner, fits the decision to
what the cluster can place (growth beyond it is asked of the Ray autoscaler, and the request
withdrawn once met or no longer wanted) and resizes the pool. The bounds and pace are the
operators' (``PUT /v1/cluster/autoscale``, kept by the job store's fleet).
"""

from __future__ import annotations

import collections
import logging
from typing import Any

from matfarm.cluster.autoscale import (
    Autoscaler,
    Decision,
    Load,
    p90,
    request_render_slots,
    room_for,
)

log = logging.getLogger(__name__)


class PoolScaler:
    """The policy's state for one runner's render pool."""

    def __init__(self) -> None:
        self.autoscaler = Autoscaler()
        self.recent: collections.deque[float] = collections.deque(maxlen=64)
        """Render times of this runner's latest renders (the policy's latency)."""
        self.scaling: dict[str, Any] = {}
        """The policy's latest decision (in the runner's heartbeat)."""
        self.requested = 0
        """Render workers asked of the Ray autoscaler (0: no request standing)."""

    def observe(self, render_s: float) -> None:
        """One render's time."""
        self.recent.append(render_s)

    def step(self, store: Any, pool: Any, running_jobs: int) -> bool:
        """Apply the policy to ``pool`` if the store has it enabled; whether it is."""
        cfg = store.autoscale("render")
        if cfg is None or not cfg.enabled:
            self.scaling = {}
            return False
        size, pending = pool.size, pool.pending()
        load = Load(workers=size, busy=min(size, pending), queued_renders=max(0, pending - size),
                    waiting_jobs=sum(store.queue_depth().values()),
                    running_jobs=running_jobs, latency_s=p90(self.recent))
        decision = self.autoscaler.decide(load, cfg)
        target = self._fit_cluster(decision, size, getattr(pool, "render_threads", 1))
        self.scaling = {"desired": decision.size, "reason": decision.reason,
                        "requested": self.requested, "min": cfg.min_workers,
                        "max": cfg.max_workers}
        if target != size:
            log.info("autoscaling the render pool %d -> %d (%s)", size, target, decision.reason)
            pool.resize(target)
        return True

    def _fit_cluster(self, decision: Decision, size: int, threads: int) -> int:
        """The size to resize to now: growth is capped at what the cluster can place (a pool
        actor that cannot be placed would hold its requests), and the Ray autoscaler is asked
        for the rest; a standing request is withdrawn once met or no longer wanted."""
        target = decision.size
        if self.requested and (size >= self.requested or target < size):
            request_render_slots(0, threads)
            self.requested = 0
        if target <= size:
            return target
        room = room_for(threads)
        if room is None or target - size <= room:
            return target
        if self.requested != target and request_render_slots(target, threads):
            self.requested = target
        return size + room

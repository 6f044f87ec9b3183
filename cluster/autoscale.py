# SPDX-License-Identifier: GPL-3.0-or-later
"""The render pool's autoscaling policy, and asking the Ray autoscaler for room.

:class:`Autoscaler` is pure logic (a clock is injected): given the load of a pool
(:class:`Load`) and its bounds (:class:`AutoscaleConfig`) it answers the size the pool should
have. It scales up at once when renders wait for a worker (sized so the waiting renders drain
within ``target_wait_s`` at the recent render latency), and down one worker at a time, only
after the pool has had spare workers and no waiting work for ``idle_s`` and nothing changed for
``down_cooldown_s``. The answer is always inside ``[min_workers, max_workers]``. docs/scaling.md
has the rules and their defaults.

:func:`room_for` and :func:`request_render_slots` are the only Ray calls here: how many more
render workers fit the cluster now, and the hint to the Ray autoscaler (KubeRay) to add nodes
for the rest. Both are harmless without an autoscaler and never raise.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from matfarm.cluster.resources import BLENDER_SLOT

log = logging.getLogger(__name__)
POOLS = ("render",)
"""Pools whose size can be autoscaled."""
MAX_WORKERS = 1024


@dataclass(frozen=True)
class AutoscaleConfig:
    """One pool's bounds and pace (operators set them; see docs/scaling.md)."""

    min_workers: int = 1
    max_workers: int = 8
    enabled: bool = False
    up_cooldown_s: float = 5.0
    """At least this long between two steps up."""
    down_cooldown_s: float = 30.0
    """At least this long after any change before a step down."""
    idle_s: float = 60.0
    """Spare workers and no waiting work for this long before a step down."""
    target_wait_s: float = 30.0
    """Renders waiting for a worker should all have started within this long."""
    down_step: int = 1
    """Workers removed per step down."""


@dataclass(frozen=True)
class Load:
    """What a pool is doing now."""

    workers: int
    busy: int
    """Workers rendering."""
    queued_renders: int = 0
    """Render requests waiting for a worker."""
    waiting_jobs: int = 0
    """Jobs queued for a runner (work about to come)."""
    running_jobs: int = 0
    latency_s: float | None = None
    """Recent render latency (p90); None when nothing rendered lately."""


@dataclass(frozen=True)
class Decision:
    """The size a pool should have, and why."""

    size: int
    reason: str


class Autoscaler:
    """See the module docstring; one instance per pool (it remembers when it last acted)."""

    def __init__(self, clock: Callable[[], float] = time.monotonic) -> None:
        self.clock = clock
        self.last_up = -math.inf
        self.last_change = -math.inf
        self.idle_since: float | None = None

    def decide(self, load: Load, cfg: AutoscaleConfig) -> Decision:
        """The size the pool should have now (``load.workers`` when it should stay)."""
        now, size = self.clock(), load.workers
        lo, hi = cfg.min_workers, max(cfg.min_workers, cfg.max_workers)
        waiting = load.queued_renders > 0 or load.waiting_jobs > 0
        spare = load.busy < size
        if waiting or not spare:
            self.idle_since = None
        elif self.idle_since is None:
            self.idle_since = now
        if size < lo or size > hi:
            return self._changed(min(max(size, lo), hi), now, "outside the bounds")
        want = _wanted(load, cfg.target_wait_s)
        if want > size and now - self.last_up >= cfg.up_cooldown_s:
            self.last_up = now
            return self._changed(min(want, hi), now, "work waits for a worker")
        if self.idle_since is not None and now - self.idle_since >= cfg.idle_s \
                and now - self.last_change >= cfg.down_cooldown_s and size > lo:
            return self._changed(max(size - cfg.down_step, load.busy, lo), now, "idle")
        return Decision(size, "steady")

    def _changed(self, size: int, now: float, reason: str) -> Decision:
        self.last_change = now
        return Decision(size, reason)


def _wanted(load: Load, target_wait_s: float) -> int:
    """Workers that would serve the waiting renders in time (``workers`` when enough)."""
    size, queued = load.workers, load.queued_renders
    if queued <= 0:
        # Jobs wait and every worker is busy: one more, for the renders they will bring.
        return size + 1 if load.waiting_jobs > 0 and load.busy >= size else size
    outstanding = load.busy + queued
    if load.latency_s is None:
        return outstanding  # nothing measured yet: one worker per outstanding render
    if queued * load.latency_s / max(size, 1) <= target_wait_s:
        return size  # the queue drains soon enough with the workers there are
    return min(outstanding, max(size + 1, math.ceil(queued * load.latency_s / target_wait_s)))


def p90(samples: Iterable[float]) -> float | None:
    """The 90th percentile of recent render times (None when there are none)."""
    values = sorted(samples)
    if not values:
        return None
    return values[min(len(values) - 1, math.ceil(0.9 * len(values)) - 1)]


def room_for(threads: int) -> int | None:
    """How many more render workers (one slot, ``threads`` CPUs each) fit the cluster now;
    None without Ray (a pool of local processes: no cluster limit known)."""
    try:
        import ray

        if not ray.is_initialized():
            return None
        free = ray.available_resources()
    except Exception as err:  # a lost GCS connection must not stop the runner
        log.warning("cannot read the cluster's free resources: %s", err)
        return 0
    slots = int(free.get(BLENDER_SLOT, 0))
    cpus = int(free.get("CPU", 0) // max(threads, 1))
    return max(0, min(slots, cpus))


def request_render_slots(workers: int, threads: int) -> bool:
    """Ask the Ray autoscaler to make room for ``workers`` render workers in all (0: withdraw
    the request); False when Ray is not connected or the call failed (logged)."""
    try:
        import ray

        if not ray.is_initialized():
            return False
        from ray.autoscaler.sdk import request_resources

        request_resources(bundles=[{BLENDER_SLOT: 1, "CPU": max(threads, 1)}] * workers)
    except Exception as err:  # no autoscaler, an old cluster: a hint that failed, no more
        log.warning("asking the Ray autoscaler for %d render workers failed: %s", workers, err)
        return False
    return True

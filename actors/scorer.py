# SPDX-License-Identifier: GPL-3.0-or-later
"""Scorers: one metric and one target image, in this process or as a Ray actor.

Both give ``await losses(jpegs, store=None, size=None)`` (lower is closer for every
selection metric) and ``name`` (the metric that really ran, e.g. ``appearance``). ``store``
names a folder of the scorer's machine where the images' descriptors are kept
(``scoring.descriptors``): for images scored again and again, such as the library's renders.
``size`` compares against the target reduced to ``size`` px instead (described once, on first
use): MCMC's cheap renders are scored so, both sides having lost the same detail.
"""

from __future__ import annotations

import asyncio
import os

import ray

from matfarm.scoring import Scorer, ScoringConfig
from matfarm.scoring.images import decode_image, square_resize


class LocalScorer:
    """A :class:`~matfarm.scoring.Scorer` run in a thread of this process."""

    def __init__(self, metric: str, target_jpeg: bytes, cfg: ScoringConfig | None = None) -> None:
        self.target, self.cfg = decode_image(target_jpeg), cfg
        self.scorer = Scorer(metric, self.target, cfg)
        self.name = self.scorer.name
        if self.scorer.metric.higher_is_better:
            raise ValueError(f"{self.name} is a similarity, not a loss: it cannot select")
        self.sized: dict[int, Scorer] = {}

    def at_size(self, size: int) -> Scorer:
        """The scorer of the target reduced to ``size`` x ``size`` px."""
        if size not in self.sized:
            small = square_resize(self.target[None], size)[0]
            self.sized[size] = Scorer(self.name, small, self.cfg)
        return self.sized[size]

    def losses_now(self, jpegs: list[bytes], store: str | None = None,
                   size: int | None = None) -> list[float]:
        """Losses, computed in the caller's thread (descriptors kept under ``store``;
        against the target at ``size`` px when given)."""
        if not jpegs:
            return []
        scorer = self.scorer if size is None else self.at_size(size)
        kept = scorer.store(store) if store else None
        return list(scorer.score_encoded(jpegs, kept).values)

    async def losses(self, jpegs: list[bytes], store: str | None = None,
                     size: int | None = None) -> list[float]:
        """Losses of the candidates against the target."""
        return await asyncio.to_thread(self.losses_now, jpegs, store, size)


@ray.remote(max_restarts=0)
class ScorerActor:
    """Ray actor around :class:`LocalScorer` (lifecycle: ready, check_health, shutdown)."""

    def __init__(self, metric: str, target_jpeg: bytes, cfg: ScoringConfig | None,
                 threads: int = 1) -> None:
        import torch

        torch.set_num_threads(threads)  # share the node with the render workers
        self.local = LocalScorer(metric, target_jpeg, cfg)

    def ready(self) -> str:
        """The metric's name."""
        return self.local.name

    def check_health(self) -> bool:
        """Always True while the process lives."""
        return True

    def losses(self, jpegs: list[bytes], store: str | None = None,
               size: int | None = None) -> list[float]:
        """See :meth:`LocalScorer.losses_now`.

        A call with a ``store`` may describe what the store lacks (the library's 179
        renders, once per machine) with every core of the machine,
        then returns to the actor's thread count: a value does not depend on the thread count
        (``tests/unit/scoring/test_appearance.py``), and the burst is over before the job's
        renders start."""
        import torch

        if store is None:
            return self.local.losses_now(jpegs, store, size)
        before = torch.get_num_threads()
        torch.set_num_threads(max(before, len(os.sched_getaffinity(0))))
        try:
            return self.local.losses_now(jpegs, store, size)
        finally:
            torch.set_num_threads(before)

    def shutdown(self) -> None:
        """Nothing to release beyond the process."""


class RayScorer:
    """Client side of a :class:`ScorerActor`."""

    def __init__(self, metric: str, target_jpeg: bytes, cfg: ScoringConfig | None = None,
                 num_cpus: float = 0.0) -> None:
        from matfarm.cluster.resources import SCORER_SLOT

        self.actor = ScorerActor.options(num_cpus=num_cpus, resources={SCORER_SLOT: 1}).remote(
            metric, target_jpeg, cfg)
        self.name = ray.get(self.actor.ready.remote())

    async def losses(self, jpegs: list[bytes], store: str | None = None,
                     size: int | None = None) -> list[float]:
        """Losses of the candidates against the target."""
        if not jpegs:
            return []
        return await self.actor.losses.remote(jpegs, store, size)

    def close(self) -> None:
        """Stop the actor."""
        ray.kill(self.actor, no_restart=True)

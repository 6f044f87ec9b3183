# SPDX-License-Identifier: GPL-3.0-or-later
"""Scorers: one metric and one target image, in this process or as a Ray actor.

Both give ``await losses(jpegs)`` (lower is closer for every selection metric) and ``name``
(the metric that really ran, e.g. ``texture-swd``).
"""

from __future__ import annotations

import asyncio
import io
from typing import Any

import ray

from matfarm.scoring import Scorer, ScoringConfig


def _images(jpegs: list[bytes]) -> list[Any]:
    from PIL import Image

    out = []
    for data in jpegs:
        with Image.open(io.BytesIO(data)) as img:
            out.append(img.convert("RGB"))
    return out


class LocalScorer:
    """A :class:`~matfarm.scoring.Scorer` run in a thread of this process."""

    def __init__(self, metric: str, target_jpeg: bytes, cfg: ScoringConfig | None = None) -> None:
        self.scorer = Scorer(metric, _images([target_jpeg])[0], cfg)
        self.name = self.scorer.name
        if self.scorer.metric.higher_is_better:
            raise ValueError(f"{self.name} is a similarity, not a loss: it cannot select")

    def losses_now(self, jpegs: list[bytes]) -> list[float]:
        """Losses, computed in the caller's thread."""
        if not jpegs:
            return []
        return list(self.scorer.score(_images(jpegs)).values)

    async def losses(self, jpegs: list[bytes]) -> list[float]:
        """Losses of the candidates against the target."""
        return await asyncio.to_thread(self.losses_now, jpegs)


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

    def losses(self, jpegs: list[bytes]) -> list[float]:
        """See :meth:`LocalScorer.losses_now`."""
        return self.local.losses_now(jpegs)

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

    async def losses(self, jpegs: list[bytes]) -> list[float]:
        """Losses of the candidates against the target."""
        if not jpegs:
            return []
        return await self.actor.losses.remote(jpegs)

    def close(self) -> None:
        """Stop the actor."""
        ray.kill(self.actor, no_restart=True)

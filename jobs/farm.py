# SPDX-License-Identifier: GPL-3.0-or-later
"""What a job runs on: a render pool, a scorer factory, a sampler factory and the settings.

A :class:`Farm` is assembled in one place, ``matfarm.farm`` (the composition root: every
command, the service, the batches and ``bench/``); the pipeline only reads it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

from matfarm.actors.pool import RenderPool
from matfarm.scoring.config import ScoringConfig
from matfarm.settings import Settings
from matfarm.workers.settings import PRESETS, RenderSettings


class Scorer(Protocol):
    """One selection metric against one target image (``actors.scorer``)."""

    name: str
    """The metric that really ran (e.g. ``appearance`` for ``auto``)."""

    async def losses(self, jpegs: list[bytes], store: str | None = None,
                     size: int | None = None) -> list[float]:
        """Loss of each JPEG against the target; lower is closer."""
        ...


ScorerFactory = Callable[[str, bytes], Scorer]
"""(metric name, target JPEG) -> a :class:`Scorer`."""
SamplerFactory = Callable[[Callable[[], Any], dict[str, Any]], Any]
"""(a factory of the sampler, Ray actor options) -> the sampler to use (e.g. a pool of Ray
replicas)."""


@dataclass
class Farm:
    """What a job runs on."""

    pool: RenderPool
    make_scorer: ScorerFactory
    cache_dir: Path
    render_settings: RenderSettings | None = None
    """Settings to render with instead of the spec's preset (threads, device...)."""
    make_sampler: SamplerFactory | None = None
    """``None``: call the sampler's factory in this process."""
    settings: Settings | None = None
    """Process settings (``matfarm.settings.Settings``) for model samplers, scoring and the
    operator's render limits; ``None``: the defaults."""
    gpus: bool = False
    """Whether the cluster has GPUs for sampler replicas."""
    resources: dict[str, float] | None = None
    """The cluster's resources (``ray.cluster_resources()``): where GPU replicas may go."""
    threads: int | None = None
    """Render threads to use with the spec's preset (when ``render_settings`` is None)."""
    render_budget_s: float = 0
    """Worker seconds each pipeline run on this farm may render (``jobs.budget``; 0: no
    limit). The service sets it for its jobs and for every pipeline run inside a batch."""

    def scoring(self) -> ScoringConfig | None:
        """The scoring configuration of this farm's settings (``MATFARM_VGG19_WEIGHTS`` ...);
        ``None`` (the defaults) when the farm has no settings."""
        if self.settings is None:
            return None
        return ScoringConfig.from_settings(self.settings)

    def process_settings(self) -> Settings:
        """This farm's settings, or the defaults."""
        return self.settings if self.settings is not None else Settings()

    def settings_for(self, preset: str) -> RenderSettings:
        """What this farm renders a job of render preset ``preset`` with (the preset, this
        farm's threads, and the operator's ``MATFARM_RENDER_TIMEOUT_S``/``_MEMORY_MB``)."""
        if self.render_settings is not None:
            return self.render_settings
        settings = PRESETS[preset]
        if self.threads is not None:
            settings = settings.replace(threads=self.threads)
        if self.settings is not None:  # the operator's per-render limits
            settings = settings.replace(timeout_s=self.settings.render_timeout_s,
                                        memory_mb=self.settings.render_memory_mb)
        return settings

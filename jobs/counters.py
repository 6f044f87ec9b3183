# SPDX-License-Identifier: GPL-3.0-or-later
"""Service counters and the render-latency histogram (``/metrics``): the counter part of
:class:`~matfarm.jobs.store.JobStore`."""

from __future__ import annotations

from typing import Any

from matfarm.jobs import keys

RENDER_BUCKETS = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0)
"""Upper bounds (seconds) of the render-latency histogram."""


class Counters:
    """Counters on the Redis client ``r``."""

    r: Any

    def count(self, name: str, by: float = 1.0) -> None:
        """Add to a counter."""
        self.r.hincrbyfloat(keys.metrics(), name, by)

    def observe_render(self, seconds: float) -> None:
        """One render's latency into the histogram."""
        pipe = self.r.pipeline()
        for bound in RENDER_BUCKETS:
            if seconds <= bound:
                pipe.hincrby(keys.metrics(), f"render_bucket:{bound}", 1)
        pipe.hincrby(keys.metrics(), "render_bucket:+Inf", 1)
        pipe.hincrbyfloat(keys.metrics(), "render_seconds_sum", seconds)
        pipe.execute()

    def counters(self) -> dict[str, float]:
        """Every counter."""
        return {k.decode(): float(v) for k, v in self.r.hgetall(keys.metrics()).items()}

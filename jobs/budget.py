# SPDX-License-Identifier: GPL-3.0-or-later
"""A job's render-time budget: worker seconds a job may spend before it stops asking.

The service gives every job the same budget (``MATFARM_JOB_RENDER_BUDGET_S``), so one user's
job (N up to 10,000, MCMC up to 100,000 proposals) cannot hold the farm. :class:`RenderBudget`
wraps the job's render pool and adds up the worker time of every result it hands back
(``exec_s + render_s``: the program's execution and the render; renders kept from an earlier
attempt of the same job count too, so a resumed job does not get a fresh budget). The
library's own renders (``jobs.library_index``: made once per machine and cached for every
job) are not the job's and do not count. The stages
ask :func:`exhausted` before they start more work: colour fitting stops between rounds, MCMC
stops between steps, and sampling stops drawing candidates (the ones already rendering finish
and count) once it has a valid one, or at twice the budget without one (so that a budget
spent on colour fitting still leaves a result, and a job whose programs never render still
ends). The job then ends as usual with the best it has, its result saying
``stopped: "render_budget"``. Overshoot is at most one round of requests; the export of the
best material is always allowed (one render).

Batches (``eval``, ``library``, ``augment`` jobs) have two budgets: each pipeline run inside
one (an image of an evaluation or of a library build) gets the per-job budget, as a ``run``
job would (``Farm.render_budget_s``), and the batch as a whole gets
``MATFARM_BATCH_RENDER_BUDGET_S``: once the batch has used it, the items not yet started are
skipped (not run, not in the ledger, counted as ``skipped``); the items already running
finish. A resumed batch starts from the worker seconds its checkpoint recorded.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable
from typing import Any

from matfarm.workers.protocol import RenderRequest, RenderResult

SHARED = ("library",)
"""Request tags (their first element) whose renders serve every job, not this one."""


def shared(tag: Hashable) -> bool:
    """Whether a result's tag marks a shared render; a pool view's ``(key, tag)`` wrapping
    (a batch's items each have one) is looked through."""
    while isinstance(tag, tuple) and len(tag) == 2 and isinstance(tag[1], tuple):
        tag = tag[1]
    return isinstance(tag, tuple) and bool(tag) and tag[0] in SHARED


class RenderBudget:
    """A render pool (the ``RenderPool`` interface) that counts its results' worker time."""

    def __init__(self, pool: Any, seconds: float,
                 on_exhausted: Callable[[float, float], None] | None = None,
                 used: float = 0.0) -> None:
        if seconds <= 0:
            raise ValueError("a render budget must be positive")
        self.pool, self.seconds, self.on_exhausted = pool, float(seconds), on_exhausted
        self.used = max(0.0, float(used))
        """Worker seconds counted so far (``used``: what an earlier attempt counted)."""
        self.exhausted = False

    @property
    def size(self) -> int:
        """Workers behind it."""
        return self.pool.size

    @property
    def stats(self) -> Any:
        return self.pool.stats

    def submit(self, tag: Hashable, req: RenderRequest) -> None:
        self.pool.submit(tag, req)

    async def next(self) -> tuple[Hashable, RenderResult]:
        """The next result, its worker time counted."""
        tag, res = await self.pool.next()
        if not shared(tag):
            self.used += max(0.0, res.exec_s) + max(0.0, res.render_s)
        if not self.exhausted and self.used >= self.seconds:
            self.exhausted = True
            if self.on_exhausted is not None:
                self.on_exhausted(self.used, self.seconds)
        return tag, res

    def cancel(self, tags: Iterable[Hashable]) -> None:
        self.pool.cancel(tags)

    def pending(self) -> int:
        return self.pool.pending()

    def resize(self, n: int) -> None:
        self.pool.resize(n)

    def close(self) -> None:
        self.pool.close()

    def __getattr__(self, name: str) -> Any:  # what else the wrapped pool offers (kept())
        if name == "pool":
            raise AttributeError(name)
        return getattr(self.pool, name)


def exhausted(pool: Any, factor: float = 1.0) -> bool:
    """Whether ``pool`` is a :class:`RenderBudget` that has used ``factor`` x its budget."""
    return isinstance(pool, RenderBudget) and pool.used >= factor * pool.seconds


def report(pool: Any) -> dict[str, float]:
    """``render_budget_s`` and ``render_used_s`` of a :class:`RenderBudget` ({} for another
    pool): what a result or a summary says of the budget it ran under."""
    if not isinstance(pool, RenderBudget):
        return {}
    return {"render_budget_s": pool.seconds, "render_used_s": round(pool.used, 3)}

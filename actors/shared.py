# SPDX-License-Identifier: GPL-3.0-or-later
"""One render pool shared by concurrent jobs.

A render pool hands out finished requests in any order to one consumer. :class:`SharedPool`
lets several jobs use one pool at once: each job gets a :class:`PoolView` with the pool's
interface (``submit``, ``next``, ``cancel``, ``size``); requests are tagged ``(job, tag)``, and
one pump task routes every finished request to its job's view. Closing a view cancels
whatever that job still has queued or running, which is how a cancelled job frees the pool.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Hashable, Iterable
from typing import Any

from matfarm.actors.pool import PoolEmpty, RenderPool
from matfarm.workers.protocol import RenderRequest, RenderResult

log = logging.getLogger(__name__)


class PoolView:
    """A job's window on a :class:`SharedPool`."""

    def __init__(self, shared: SharedPool, job: str) -> None:
        self.shared, self.job = shared, job
        self.outstanding: set[Hashable] = set()
        self.results: asyncio.Queue[tuple[Hashable, RenderResult]] = asyncio.Queue()
        self.on_result: Any = None
        """Called with each result this view hands out (metrics)."""

    @property
    def size(self) -> int:
        """Workers of the shared pool."""
        return self.shared.pool.size

    def submit(self, tag: Hashable, req: RenderRequest) -> None:
        """Queue ``req`` for this job."""
        self.outstanding.add(tag)
        self.shared.pool.submit((self.job, tag), req)
        self.shared.wake()

    async def next(self) -> tuple[Hashable, RenderResult]:
        """This job's next finished request."""
        if self.results.empty() and not self.outstanding:
            raise PoolEmpty("no render requests queued or running for this job")
        self.shared.wake()
        tag, res = await self.results.get()
        if self.on_result is not None:
            self.on_result(res)
        return tag, res

    def cancel(self, tags: Iterable[Hashable]) -> None:
        """Withdraw or abort some of this job's requests (results of theirs that finished but
        were not taken yet are dropped too)."""
        tags = set(tags)
        if not self.results.empty():
            kept = [x for x in _drain(self.results) if x[0] not in tags]
            for x in kept:
                self.results.put_nowait(x)
        tags &= self.outstanding
        self.outstanding -= tags
        self.shared.pool.cancel((self.job, t) for t in tags)

    def pending(self) -> int:
        """This job's requests queued or running."""
        return len(self.outstanding)

    def resize(self, n: int) -> None:
        """Jobs do not resize a shared pool."""
        raise NotImplementedError("resize the shared pool, not a job's view")

    def close(self) -> None:
        """Cancel everything this job still has in the pool."""
        self.cancel(set(self.outstanding))
        self.shared.views.pop(self.job, None)


def _drain(queue: asyncio.Queue) -> list[Any]:
    out = []
    while not queue.empty():
        out.append(queue.get_nowait())
    return out


class SharedPool:
    """See the module docstring."""

    def __init__(self, pool: RenderPool) -> None:
        self.pool = pool
        self.views: dict[str, PoolView] = {}
        self._pump: asyncio.Task | None = None

    def view(self, job: str) -> PoolView:
        """A view for ``job`` (one per job)."""
        view = self.views[job] = PoolView(self, job)
        return view

    def wake(self) -> None:
        """Make sure the pump runs while any view waits for results."""
        if self._pump is None or self._pump.done():
            self._pump = asyncio.get_running_loop().create_task(self._run())

    async def _run(self) -> None:
        while any(v.outstanding for v in self.views.values()):
            try:
                (job, tag), res = await self.pool.next()
            except PoolEmpty:
                return
            except Exception as err:  # the pool broke: fail what waits rather than hang
                log.error("the shared render pool failed: %s", err)
                for view in self.views.values():
                    for t in list(view.outstanding):
                        view.results.put_nowait((t, RenderResult(
                            request_id="", valid=False, error_kind="crash",
                            reason=f"the render pool failed: {err}")))
                    view.outstanding.clear()
                return
            view = self.views.get(job)
            if view is not None and tag in view.outstanding:
                view.outstanding.discard(tag)
                view.results.put_nowait((tag, res))

    def close(self) -> None:
        """Stop the pump and close the pool."""
        if self._pump is not None:
            self._pump.cancel()
        self.pool.close()

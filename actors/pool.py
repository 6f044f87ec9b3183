# SPDX-License-Identifier: GPL-3.0-or-later
"""Render pools: submit tagged requests, get results as they finish.

Two implementations behind one interface (:class:`RenderPool`):

- :class:`RayRenderPool`: one :class:`~matfarm.actors.render.RenderActor` per Blender slot.
  A request goes to an idle actor (one request per actor at a time, so a queued request can
  always be withdrawn). An actor that dies (its process killed, its node lost) or hangs past the
  request's timeout plus a margin is killed and replaced, and its request is retried once.
- :class:`LocalRenderPool`: supervised Blender children in this process's threads, no Ray (for
  tests and one-process runs).

In both, a request whose Blender child crashed is retried once on a fresh child (a program that
crashes Blender does so twice and is reported as ``crash``); ``cancel`` drops queued requests and
aborts running ones, whose results are discarded; ``resize`` grows or shrinks the pool while it
works (busy workers retire when their request finishes).
"""

from __future__ import annotations

import asyncio
import collections
import logging
import threading
import time
from collections.abc import Hashable, Iterable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any, Protocol

from matfarm.errors import MatfarmError
from matfarm.workers.protocol import RenderRequest, RenderResult
from matfarm.workers.supervisor import Supervisor, WorkerSettings

log = logging.getLogger(__name__)
HANG_MARGIN_S = 60.0
POLL_S = 0.5


class PoolEmpty(MatfarmError):
    """``next`` was awaited with nothing queued or running."""


@dataclass
class PoolStats:
    """Counters of one pool."""

    submitted: int = 0
    completed: int = 0
    cancelled: int = 0
    retried: int = 0
    replaced: int = 0
    """Actors or children replaced after dying or hanging."""
    busy_s: float = 0.0
    """Summed wall time of completed requests (for utilisation)."""
    render_s: list[float] = field(default_factory=list)


class RenderPool(Protocol):
    """What jobs need from a render pool."""

    stats: PoolStats

    @property
    def size(self) -> int:
        """Workers in service."""
        ...

    def submit(self, tag: Hashable, req: RenderRequest) -> None:
        """Queue ``req``; its result comes back from :meth:`next` with ``tag``."""
        ...

    async def next(self) -> tuple[Hashable, RenderResult]:
        """The next finished request (any order)."""
        ...

    def cancel(self, tags: Iterable[Hashable]) -> None:
        """Withdraw queued requests and abort running ones; their results never come back."""
        ...

    def pending(self) -> int:
        """Requests queued or running."""
        ...

    def resize(self, n: int) -> None:
        """Grow or shrink to ``n`` workers."""
        ...

    def close(self) -> None:
        """Stop every worker."""
        ...


@dataclass
class _Task:
    tag: Hashable
    req: RenderRequest
    attempt: int = 0
    started: float = 0.0
    worker: Any = None


def _retryable(result: RenderResult) -> bool:
    return result.error_kind == "crash"


class _Base:
    """Queue, cancellation and retry bookkeeping shared by both pools."""

    def __init__(self) -> None:
        self.stats = PoolStats()
        self._queue: collections.deque[_Task] = collections.deque()
        self._running: dict[Any, _Task] = {}
        self._cancelled: set[Hashable] = set()
        self._idle: list[Any] = []

    def submit(self, tag: Hashable, req: RenderRequest) -> None:
        """Queue ``req`` under ``tag``."""
        self._cancelled.discard(tag)
        self._queue.append(_Task(tag, req))
        self.stats.submitted += 1
        self._dispatch()

    def pending(self) -> int:
        """Requests queued or running."""
        return len(self._queue) + len(self._running)

    def _finish(self, task: _Task, result: RenderResult) -> RenderResult | None:
        """The result to hand out, or None (cancelled, or queued again for a retry)."""
        if task.tag in self._cancelled:
            self.stats.cancelled += 1
            return None
        if _retryable(result) and task.attempt == 0:
            log.warning("render %s failed (%s: %s); retrying once", task.tag,
                        result.error_kind, result.reason)
            self.stats.retried += 1
            self._queue.appendleft(_Task(task.tag, task.req, attempt=1))
            return None
        self.stats.completed += 1
        self.stats.busy_s += time.monotonic() - task.started
        if result.render_s:
            self.stats.render_s.append(result.render_s)
        return result

    def _dispatch(self) -> None:
        """Hand queued requests to idle workers (cancelled ones are dropped here)."""
        while self._queue and self._idle:
            task = self._queue.popleft()
            if task.tag in self._cancelled:
                self.stats.cancelled += 1
                continue
            worker = self._idle.pop(0)
            task.worker, task.started = worker, time.monotonic()
            self._running[self._start(worker, task.req)] = task

    def _start(self, worker: Any, req: RenderRequest) -> Any:  # pragma: no cover - interface
        """Start ``req`` on ``worker``; returns the handle ``next`` waits on."""
        raise NotImplementedError


class LocalRenderPool(_Base):
    """Supervised Blender children driven from threads of this process."""

    def __init__(self, size: int, settings: WorkerSettings | None = None) -> None:
        super().__init__()
        self.settings = settings or WorkerSettings()
        self._idle: list[Supervisor] = [Supervisor(self.settings) for _ in range(size)]
        self._all = list(self._idle)
        self._retire = 0
        self._threads = ThreadPoolExecutor(max_workers=max(size, 1) + 4)
        self._running: dict[Future, _Task] = {}
        self._lock = threading.Lock()

    @property
    def size(self) -> int:
        """Workers in service."""
        return len(self._all) - self._retire

    def _start(self, sup: Supervisor, req: RenderRequest) -> Future:
        return self._threads.submit(sup.render, req)

    async def next(self) -> tuple[Hashable, RenderResult]:
        """The next finished request."""
        while True:
            self._dispatch()
            if not self._running:
                raise PoolEmpty("no render requests queued or running")
            done, _ = await asyncio.to_thread(_first_done, list(self._running))
            for fut in done:
                task = self._running.pop(fut)
                self._release(task.worker)
                out = self._finish(task, fut.result())
                if out is not None:
                    self._dispatch()
                    return task.tag, out

    def _release(self, sup: Supervisor) -> None:
        if self._retire > 0:
            self._retire -= 1
            self._all.remove(sup)
            sup.close()
            return
        self._idle.append(sup)

    def cancel(self, tags: Iterable[Hashable]) -> None:
        """Withdraw or abort the requests with these tags."""
        tags = set(tags)
        self._cancelled |= tags
        for task in self._running.values():
            if task.tag in tags:
                task.worker.abort()

    def resize(self, n: int) -> None:
        """Grow or shrink to ``n`` children."""
        n = max(n, 1)
        while self.size < n:
            if self._retire:
                self._retire -= 1
                continue
            sup = Supervisor(self.settings)
            self._all.append(sup)
            self._idle.append(sup)
        while self.size > n:
            if self._idle:
                sup = self._idle.pop()
                self._all.remove(sup)
                sup.close()
            else:
                self._retire += 1
        self._dispatch()

    def close(self) -> None:
        """Stop every child."""
        for sup in self._all:
            sup.abort()
            sup.close()
        self._threads.shutdown(wait=False, cancel_futures=True)


def _first_done(futures: list[Future]) -> tuple[set[Future], set[Future]]:
    from concurrent.futures import FIRST_COMPLETED, wait

    return wait(futures, return_when=FIRST_COMPLETED)


class RayRenderPool(_Base):
    """Render actors on Ray (see the module docstring)."""

    def __init__(self, size: int, settings: WorkerSettings | None = None,
                 render_threads: int = 1, hang_margin_s: float = HANG_MARGIN_S) -> None:
        super().__init__()
        import ray  # noqa: F401 - fail early when Ray is missing

        self.settings = settings or WorkerSettings()
        self.render_threads = render_threads
        self.hang_margin_s = hang_margin_s
        self._actors: list[Any] = []
        self._idle: list[Any] = []
        self._retire: set[Any] = set()
        self._running: dict[Any, _Task] = {}
        self._done: collections.deque[tuple[Hashable, RenderResult]] = collections.deque()
        for _ in range(max(size, 1)):
            self._add()

    @property
    def size(self) -> int:
        """Actors in service."""
        return len(self._actors) - len(self._retire)

    def actors(self) -> list[Any]:
        """Handles of the actors in service (for operators and tests)."""
        return [a for a in self._actors if a not in self._retire]

    def _add(self) -> Any:
        from matfarm.actors.render import RenderActor
        from matfarm.cluster.resources import BLENDER_SLOT

        actor = RenderActor.options(num_cpus=self.render_threads,
                                    resources={BLENDER_SLOT: 1}).remote(self.settings)
        self._actors.append(actor)
        self._idle.append(actor)
        return actor

    def _drop(self, actor: Any) -> None:
        import ray

        if actor in self._actors:
            self._actors.remove(actor)
        if actor in self._idle:
            self._idle.remove(actor)
        self._retire.discard(actor)
        ray.kill(actor, no_restart=True)

    def _start(self, actor: Any, req: RenderRequest) -> Any:
        from matfarm.workers.protocol import encode

        return actor.render.remote(encode(req))

    async def next(self) -> tuple[Hashable, RenderResult]:
        """The next finished request; dead and hung actors are replaced on the way."""
        import ray

        while True:
            self._dispatch()
            if self._done:
                return self._done.popleft()
            if not self._running:
                raise PoolEmpty("no render requests queued or running")
            ready, _ = await asyncio.to_thread(ray.wait, list(self._running), num_returns=1,
                                               timeout=POLL_S)
            if not ready:
                self._reap_hung()
                if self._done:
                    return self._done.popleft()
                continue
            task = self._running.pop(ready[0])
            out = self._collect(task, ready[0])
            if out is not None:
                self._dispatch()
                return task.tag, out

    def _collect(self, task: _Task, ref: Any) -> RenderResult | None:
        import ray
        from ray.exceptions import RayActorError, RayTaskError, WorkerCrashedError

        from matfarm.workers.protocol import decode

        try:
            result = decode(ray.get(ref), RenderResult)
        except RayTaskError as err:  # the actor raised: a crash of this request, retried once
            log.warning("render actor failed serving %s: %s", task.tag, err)
            self._release(task.worker)
            return self._finish(task, RenderResult(
                request_id=task.req.request_id, valid=False, error_kind="crash",
                reason=f"the render actor failed: {str(err).splitlines()[-1]}"))
        except (RayActorError, WorkerCrashedError) as err:
            log.warning("render actor died serving %s: %s", task.tag, err)
            self._replace(task.worker)
            result = RenderResult(request_id=task.req.request_id, valid=False,
                                  error_kind="crash", reason=f"the render actor died: {err}")
            return self._finish(task, result)
        self._release(task.worker)
        return self._finish(task, result)

    def _release(self, actor: Any) -> None:
        if actor in self._retire:
            self._drop(actor)
        elif actor in self._actors:
            self._idle.append(actor)

    def _replace(self, actor: Any) -> None:
        retiring = actor in self._retire
        self._drop(actor)
        self.stats.replaced += 1
        if not retiring:
            self._add()

    def _reap_hung(self) -> None:
        """Kill actors stuck past their request's timeout; a second hang is handed out."""
        now = time.monotonic()
        for ref, task in list(self._running.items()):
            if now - task.started > task.req.settings.timeout_s + self.hang_margin_s:
                log.error("render actor hung on %s; killing it", task.tag)
                del self._running[ref]
                self._replace(task.worker)
                result = RenderResult(request_id=task.req.request_id, valid=False,
                                      error_kind="crash", reason="the render actor hung")
                final = self._finish(task, result)
                if final is not None:
                    self._done.append((task.tag, final))

    def cancel(self, tags: Iterable[Hashable]) -> None:
        """Withdraw queued requests and abort running ones."""
        tags = set(tags)
        self._cancelled |= tags
        for task in self._running.values():
            if task.tag in tags:
                task.worker.abort.remote()

    def resize(self, n: int) -> None:
        """Grow or shrink to ``n`` actors; busy actors retire after their request."""
        n = max(n, 1)
        while self.size < n:
            if self._retire:
                self._retire.pop()
                continue
            self._add()
        while self.size > n:
            if self._idle:
                self._drop(self._idle[-1])
            else:
                busy = [a for a in self._actors if a not in self._retire]
                self._retire.add(busy[-1])
        self._dispatch()

    def close(self) -> None:
        """Kill every actor."""
        for actor in list(self._actors):
            self._drop(actor)

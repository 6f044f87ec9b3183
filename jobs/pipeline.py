# SPDX-License-Identifier: GPL-3.0-or-later
"""One job, end to end: N/K sampling with validation in flight, selection, MCMC, outputs.

The stages are plain async functions over a render pool and a scorer, so a job runs the same
on Ray actors (``actors.pool.RayRenderPool``, ``actors.scorer.RayScorer``) and in one process
(``LocalRenderPool``, ``LocalScorer``).

Accounting is sequential although execution is not: results are ordered by sample index,
``n`` is the index of the K-th valid candidate + 1 (or the number tried), ``k`` the valid ones
among them, correctness k/n; surplus in-flight renders are cancelled and discarded. MCMC is
``jobs.mcmc``.
"""

from __future__ import annotations

import logging
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import msgspec

from matfarm.actors.pool import RenderPool
from matfarm.jobs import events
from matfarm.jobs.budget import exhausted as budget_spent
from matfarm.jobs.events import Progress
from matfarm.jobs.models import CandidateRecord, JobSpec
from matfarm.samplers.base import Sampler, SampleRequest
from matfarm.workers.protocol import RenderRequest, RenderResult
from matfarm.workers.settings import RenderSettings

log = logging.getLogger(__name__)


@dataclass
class Tried:
    """A finished candidate."""

    record: CandidateRecord
    source: str
    result: RenderResult
    response: str | None = None
    """The model's raw response, when there was one."""


@dataclass
class Sampling:
    """What the sampling stage produced (sample order, surplus dropped)."""

    tried: list[Tried]
    n: int
    k: int
    selected: int | None
    wall_s: float = 0.0
    sampler_s: float = 0.0
    """Time spent waiting for the sampler."""
    render_s: float = 0.0
    """Summed render time of the counted candidates."""

    @property
    def correctness(self) -> float:
        """k / n."""
        return self.k / self.n if self.n else 0.0


def _request(source: str, settings: RenderSettings, name: str) -> RenderRequest:
    return RenderRequest(request_id=uuid.uuid4().hex, source=source, name=name,
                         settings=settings, describe=True)


def _bound(done: dict[int, Tried], k: int) -> int | None:
    """The index of the K-th valid finished candidate: nothing after it can count."""
    valid = sorted(i for i, t in done.items() if t.record.valid)
    return valid[k - 1] if len(valid) >= k else None


def _budget_left(pool: RenderPool, done: dict[int, Tried]) -> bool:
    """Room for another candidate in the job's render budget (``jobs.budget``): under it, or
    under twice it while no candidate is valid yet."""
    return not budget_spent(pool, 1.0 if any(t.record.valid for t in done.values()) else 2.0)


def _prefix(done: dict[int, Tried], k: int) -> tuple[int, int, bool]:
    """(n, valid count, reached K) over the finished prefix 0, 1, 2, ..."""
    i = valid = 0
    while i in done:
        valid += done[i].record.valid
        i += 1
        if valid == k:
            return i, valid, True
    return i, valid, False


async def sample_stage(spec: JobSpec, sampler: Sampler, request: SampleRequest,
                       pool: RenderPool, scorer: Any, settings: RenderSettings,
                       progress: Progress = events.quiet,
                       on_tried: Callable[[Tried], None] | None = None) -> Sampling:
    """Stream candidates into the pool until K valid (in sample order) or N tried.

    ``on_tried`` sees every finished candidate as it finishes (surplus ones included);
    ``progress`` gets ``("sampling", counts + the candidate's record)`` for each.
    """
    start = time.monotonic()
    stream = sampler.stream(request)
    sources: dict[int, tuple[str, str, str | None]] = {}
    done: dict[int, Tried] = {}
    in_flight: set[int] = set()
    limit = max(2, 2 * pool.size)
    exhausted, reached, produced, sampler_s = False, False, 0, 0.0
    try:
        while True:
            bound = _bound(done, spec.k)
            while not exhausted and not reached and len(in_flight) < limit \
                    and (bound is None or produced <= bound) and _budget_left(pool, done):
                t0 = time.monotonic()
                try:
                    cand = await anext(stream)
                except StopAsyncIteration:
                    exhausted = True
                    break
                finally:
                    sampler_s += time.monotonic() - t0
                produced += 1
                sources[cand.index] = (cand.source, cand.origin, cand.response)
                if cand.rejected is not None:
                    done[cand.index] = Tried(CandidateRecord(
                        index=cand.index, origin=cand.origin, valid=False,
                        error_kind=cand.error_kind or "policy", reason=cand.rejected),
                        cand.source, RenderResult(request_id="", valid=False,
                                                  error_kind=cand.error_kind or "policy"),
                        cand.response)
                    _report(done[cand.index], done, spec, progress, on_tried)
                    continue
                pool.submit(("cand", cand.index),
                            _request(cand.source, settings, f"candidate {cand.index}"))
                in_flight.add(cand.index)
            n, valid, reached = _prefix(done, spec.k)
            if bound is not None:
                surplus = {i for i in in_flight if i > bound}
                pool.cancel(("cand", i) for i in surplus)
                in_flight -= surplus
            if not in_flight:
                break
            (_, index), res = await pool.next()
            in_flight.discard(index)
            source, origin, response = sources[index]
            loss = (await scorer.losses([res.jpeg]))[0] if res.valid else None
            done[index] = Tried(CandidateRecord(
                index=index, origin=origin, valid=res.valid, error_kind=res.error_kind,
                reason=res.reason, jpeg_bytes=res.jpeg_bytes, loss=loss, exec_s=res.exec_s,
                render_s=res.render_s), source, res, response)
            _report(done[index], done, spec, progress, on_tried)
    finally:
        await stream.aclose()
    n, k, _ = _prefix(done, spec.k)
    tried = [done[i] for i in range(n)]
    valid = [t for t in tried if t.record.valid]
    selected = min(valid, key=lambda t: (t.record.loss, t.record.index)).record.index \
        if valid else None
    return Sampling(tried=tried, n=n, k=k, selected=selected,
                    wall_s=time.monotonic() - start, sampler_s=sampler_s,
                    render_s=sum(t.record.render_s for t in tried))


def _report(tried: Tried, done: dict[int, Tried], spec: JobSpec, progress: Progress,
            on_tried: Callable[[Tried], None] | None) -> None:
    if on_tried is not None:
        on_tried(tried)
    n, valid, _ = _prefix(done, spec.k)
    progress(events.Sampling(
        tried=len(done), valid=sum(t.record.valid for t in done.values()), n=n, k=valid,
        k_target=spec.k, n_max=spec.n, candidate=msgspec.to_builtins(tried.record)))

# SPDX-License-Identifier: GPL-3.0-or-later
"""Sampler replicas: samplers in Ray actors, streamed back to jobs as candidates appear.

:class:`SamplerActor` is an async actor holding one sampler (the render actor's lifecycle:
ready, check_health, reconfigure, drain, shutdown) and exposes its stream as a Ray streaming
generator; several jobs stream from one replica at once (a vLLM engine batches them together;
blocking backends run their work in threads). :class:`SamplerPool` keeps ``replicas`` of one
factory and implements the sampler interface, so a job cannot tell it from an in-process
sampler: each stream goes to the replica with the fewest open streams, closing the stream
cancels the remote generator, and a replica that dies mid-stream is replaced and the stream
resumed on it from the next candidate (candidate i depends only on the seed and i).
"""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass, field
from typing import Any

import msgspec
import ray
from ray.exceptions import RayActorError

from matfarm.errors import SamplerError
from matfarm.samplers.base import Candidate, Sampler, SampleRequest

log = logging.getLogger(__name__)
CONTROL = "control"


@ray.remote(max_restarts=0, concurrency_groups={CONTROL: 1})
class SamplerActor:
    """One sampler replica."""

    def __init__(self, factory: Callable[[], Sampler]) -> None:
        self.sampler = factory()
        self.draining = False
        self.streams = 0

    async def ready(self) -> str:
        """The sampler's name."""
        return self.sampler.name

    @ray.method(concurrency_group=CONTROL)
    async def check_health(self) -> bool:
        """True while the replica takes work."""
        return not self.draining

    async def reconfigure(self, factory: Callable[[], Sampler]) -> None:
        """Replace the sampler."""
        self.sampler = factory()

    async def stream(self, request: SampleRequest):
        """Candidates as they are produced (a Ray streaming generator)."""
        if self.draining:
            return
        self.streams += 1
        agen = self.sampler.stream(request)
        try:
            async for cand in agen:
                yield cand
        finally:
            self.streams -= 1
            await agen.aclose()

    @ray.method(concurrency_group=CONTROL)
    async def drain(self) -> int:
        """Take no new streams; the number still open."""
        self.draining = True
        return self.streams

    @ray.method(concurrency_group=CONTROL)
    async def shutdown(self) -> None:
        """Stop taking work (the process ends when the actor is killed)."""
        self.draining = True


@dataclass
class _Replica:
    actor: Any
    open: int = 0


@dataclass
class SamplerPool:
    """``replicas`` copies of one sampler, each a :class:`SamplerActor`."""

    factory: Callable[[], Sampler]
    replicas: int = 1
    options: dict[str, Any] = field(default_factory=dict)
    """Ray actor options for each replica (``num_cpus``, ``num_gpus``, ``resources``)."""
    max_resumes: int = 2
    """Replica deaths one stream survives."""

    def __post_init__(self) -> None:
        if self.replicas < 1:
            raise ValueError("a sampler pool needs at least one replica")
        self.pool: list[_Replica] = []
        self.replaced = 0
        self.resize(self.replicas)
        self.name = ray.get(self.pool[0].actor.ready.remote())

    def _start(self) -> _Replica:
        options = {"num_cpus": 0, **self.options}
        total = ray.cluster_resources()
        wants = {"CPU": options.get("num_cpus", 0), "GPU": options.get("num_gpus", 0),
                 **options.get("resources", {})}
        short = {k: v for k, v in wants.items() if v and total.get(k, 0) < v}
        if short:
            raise SamplerError(f"a sampler replica needs {short}; the cluster has"
                               f" {({k: total.get(k, 0) for k in short})}")
        return _Replica(SamplerActor.options(**options).remote(self.factory))

    def resize(self, replicas: int) -> None:
        """Grow or shrink to ``replicas``; replicas removed finish their open streams first
        only if they are idle (busy ones are drained and killed when their streams end)."""
        while len(self.pool) < replicas:
            self.pool.append(self._start())
        for rep in sorted(self.pool, key=lambda r: r.open)[:max(0, len(self.pool) - replicas)]:
            self.pool.remove(rep)
            rep.actor.drain.remote()
            if not rep.open:
                ray.kill(rep.actor, no_restart=True)
        self.replicas = replicas
        ray.get([r.actor.ready.remote() for r in self.pool])

    def _replace(self, dead: _Replica) -> None:
        if dead in self.pool:
            self.pool[self.pool.index(dead)] = self._start()
            self.replaced += 1

    async def stream(self, request: SampleRequest) -> AsyncIterator[Candidate]:
        """Candidates in order from the least busy replica, resumed elsewhere if it dies."""
        nxt, resumes = request.start, 0
        while nxt < request.n:
            rep = min(self.pool, key=lambda r: r.open)
            rep.open += 1
            gen = rep.actor.stream.options(num_returns="streaming").remote(
                msgspec.structs.replace(request, start=nxt))
            try:
                async for ref in gen:
                    cand = await ref
                    nxt = cand.index + 1
                    yield cand
                return
            except RayActorError as err:
                resumes += 1
                log.warning("sampler replica died at candidate %d (%s); resuming", nxt, err)
                self._replace(rep)
                if resumes > self.max_resumes:
                    raise SamplerError(f"sampler replicas died {resumes} times in one stream;"
                                       f" last: {err}") from err
            finally:
                rep.open -= 1
                ray.cancel(gen)
                if rep not in self.pool and not rep.open:
                    ray.kill(rep.actor, no_restart=True)

    def close(self) -> None:
        """Kill every replica."""
        for rep in self.pool:
            ray.kill(rep.actor, no_restart=True)
        self.pool = []


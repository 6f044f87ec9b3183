# SPDX-License-Identifier: GPL-3.0-or-later
"""Sampler replicas: a sampler in a Ray actor, streamed back to the job as candidates appear.

:class:`SamplerActor` holds one sampler (the same lifecycle as the render actor: ready,
check_health, reconfigure, drain, shutdown) and exposes its stream as a Ray streaming
generator. :class:`RemoteSampler` is the job's side: it implements the sampler interface, so a
job cannot tell a replica from an in-process sampler; closing its stream cancels the remote
generator.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator, Callable

import ray

from matfarm.samplers.base import Candidate, Sampler, SampleRequest

CONTROL = "control"


@ray.remote(max_restarts=0, concurrency_groups={CONTROL: 1})
class SamplerActor:
    """One sampler replica."""

    def __init__(self, factory: Callable[[], Sampler]) -> None:
        self.sampler = factory()
        self.draining = False

    def ready(self) -> str:
        """The sampler's name."""
        return self.sampler.name

    @ray.method(concurrency_group=CONTROL)
    def check_health(self) -> bool:
        """True while the replica takes work."""
        return not self.draining

    def reconfigure(self, factory: Callable[[], Sampler]) -> None:
        """Replace the sampler."""
        self.sampler = factory()

    def stream(self, request: SampleRequest):
        """Candidates as they are produced (a Ray streaming generator)."""
        if self.draining:
            return
        loop = asyncio.new_event_loop()
        agen = self.sampler.stream(request)
        try:
            while True:
                try:
                    yield loop.run_until_complete(anext(agen))
                except StopAsyncIteration:
                    return
        finally:
            loop.run_until_complete(agen.aclose())
            loop.close()

    @ray.method(concurrency_group=CONTROL)
    def drain(self) -> None:
        """Take no new streams."""
        self.draining = True

    @ray.method(concurrency_group=CONTROL)
    def shutdown(self) -> None:
        """Stop taking work (the process ends when the actor is killed)."""
        self.draining = True


class RemoteSampler:
    """The sampler interface over a :class:`SamplerActor`."""

    def __init__(self, factory: Callable[[], Sampler], num_cpus: float = 0.0,
                 resources: dict[str, float] | None = None) -> None:
        self.actor = SamplerActor.options(num_cpus=num_cpus,
                                          resources=resources or {}).remote(factory)
        self.name = ray.get(self.actor.ready.remote())

    async def stream(self, request: SampleRequest) -> AsyncIterator[Candidate]:
        """Candidates from the replica, in order."""
        gen = self.actor.stream.options(num_returns="streaming").remote(request)
        try:
            async for ref in gen:
                yield await ref
        finally:
            ray.cancel(gen)

    def close(self) -> None:
        """Kill the replica."""
        ray.kill(self.actor, no_restart=True)


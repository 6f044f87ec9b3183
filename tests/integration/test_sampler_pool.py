# SPDX-License-Identifier: GPL-3.0-or-later
"""Sampler replicas on real Ray: streams in order, least-busy placement, a replica killed
mid-stream replaced and the stream resumed, resizing, and a replica that cannot be placed."""

from __future__ import annotations

import asyncio
import os
from pathlib import Path

import pytest

from matfarm.errors import SamplerError
from matfarm.samplers.base import Candidate, SampleRequest

pytestmark = pytest.mark.ray


@pytest.fixture(scope="module")
def ray_cluster():
    from matfarm.cluster.connect import ClusterSettings, connect, disconnect

    info = connect(ClusterSettings(num_cpus=2, render_slots=1))
    yield info
    disconnect()


def counting_factory(die_at: int | None = None, marker: str = "", delay: float = 0.0):
    """A factory for a sampler whose candidates name the process that made them; with
    ``die_at``, the first replica to reach that index kills its own process."""

    class Counting:
        name = "counting"

        async def stream(self, request: SampleRequest):
            for i in range(request.start, request.n):
                if i == die_at and not Path(marker).exists():
                    Path(marker).write_text("died")
                    os._exit(1)
                await asyncio.sleep(delay)
                yield Candidate(index=i, source=f"# {i}", origin=f"pid:{os.getpid()}")

    return Counting


def _collect(pool, **kw):
    async def go():
        return [c async for c in pool.stream(SampleRequest(image_jpeg=b"", **kw))]
    return asyncio.run(go())


def test_a_replica_killed_mid_stream_is_replaced_and_the_stream_resumed(ray_cluster, tmp_path):
    from matfarm.actors.sampler import SamplerPool

    pool = SamplerPool(counting_factory(3, str(tmp_path / "died")), 1)
    try:
        cands = _collect(pool, n=8)
        assert [c.index for c in cands] == list(range(8))
        assert (tmp_path / "died").exists() and pool.replaced == 1
        pids = [c.origin for c in cands]
        assert len(set(pids[:3])) == 1 and len(set(pids[3:])) == 1 and pids[0] != pids[3]
        assert len(pool.pool) == 1  # back to its size
        again = _collect(pool, n=4, start=1)
        assert [c.index for c in again] == [1, 2, 3]
    finally:
        pool.close()


def test_streams_go_to_the_least_busy_replica_and_the_pool_resizes(ray_cluster):
    from matfarm.actors.sampler import SamplerPool

    pool = SamplerPool(counting_factory(delay=0.05), 2)

    async def two():
        async def one():
            return [c async for c in pool.stream(SampleRequest(image_jpeg=b"", n=6))]
        return await asyncio.gather(one(), one())

    try:
        a, b = asyncio.run(two())
        assert [c.index for c in a] == [c.index for c in b] == list(range(6))
        assert {c.origin for c in a} != {c.origin for c in b}  # two replicas at work
        pool.resize(1)
        assert len(pool.pool) == 1 and [c.index for c in _collect(pool, n=3)] == [0, 1, 2]
        pool.resize(3)
        assert len(pool.pool) == 3
    finally:
        pool.close()


def test_a_replica_the_cluster_cannot_place_is_refused_at_once(ray_cluster):
    from matfarm.actors.sampler import SamplerPool

    with pytest.raises(SamplerError, match="GPU"):
        SamplerPool(counting_factory(), 1, {"num_gpus": 1})

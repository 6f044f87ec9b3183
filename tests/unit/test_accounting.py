# SPDX-License-Identifier: GPL-3.0-or-later
"""Sequential N/K accounting under out-of-order completion, and MCMC never worse than its start.

The render pool and scorer are fakes here (to isolate the accounting); the real pools are
exercised in tests/integration/test_pipeline.py.
"""

from __future__ import annotations

import asyncio
import random

import pytest

from matfarm.jobs.mcmc import mcmc_stage
from matfarm.jobs.models import JobSpec
from matfarm.jobs.pipeline import sample_stage
from matfarm.materials.graph import GraphLink, GraphNode, MaterialGraph
from matfarm.samplers.base import Candidate, SampleRequest
from matfarm.workers.protocol import RenderResult
from matfarm.workers.settings import RenderSettings


class ShuffledPool:
    """Finishes queued requests in a random order; validity and image from the source."""

    def __init__(self, seed: int, size: int = 3) -> None:
        self.rng = random.Random(seed)
        self.queue: list = []
        self.cancelled: set = set()
        self.size = size
        self.submitted = 0

    def submit(self, tag, req):
        self.submitted += 1
        self.queue.append((tag, req))

    async def next(self):
        while True:
            live = [q for q in self.queue if q[0] not in self.cancelled]
            self.queue = live
            if not live:
                raise AssertionError("next() with nothing pending")
            tag, req = live.pop(self.rng.randrange(len(live)))
            self.queue = live
            await asyncio.sleep(0)
            valid = "VALID" in req.source
            return tag, RenderResult(request_id=req.request_id, valid=valid,
                                     error_kind=None if valid else "degenerate",
                                     jpeg=req.source.encode() if valid else b"",
                                     graph=_graph(req.source))

    def cancel(self, tags):
        self.cancelled |= set(tags)

    def pending(self):
        return len(self.queue)


class SourceScorer:
    """Loss = the number after 'loss=' in the program text."""

    name = "fake"

    async def losses(self, jpegs):
        return [float(j.decode().split("loss=")[1].split()[0]) for j in jpegs]


class FixedSampler:
    name = "fixed"

    def __init__(self, pattern):
        self.pattern = pattern

    async def stream(self, request):
        for i, (valid, loss) in enumerate(self.pattern[:request.n]):
            yield Candidate(index=i, source=f"{'VALID' if valid else 'BAD'} loss={loss} #{i}",
                            origin=f"fixed:{i}")


def _graph(source):
    return MaterialGraph(nodes=[GraphNode(name="Material Output",
                                          type="ShaderNodeOutputMaterial")], links=[])


def _sequential(pattern, n_max, k):
    n = valid = 0
    for ok, _ in pattern[:n_max]:
        n += 1
        valid += ok
        if valid == k:
            break
    return n, valid


@pytest.mark.parametrize("seed", range(12))
def test_n_and_k_are_what_the_sequential_loop_reports(seed):
    rng = random.Random(1000 + seed)
    pattern = [(rng.random() < 0.4, round(rng.random(), 3)) for _ in range(30)]
    spec = JobSpec(n=25, k=4, mcmc_iters=0)
    pool = ShuffledPool(seed)
    out = asyncio.run(sample_stage(spec, FixedSampler(pattern), SampleRequest(
        image_jpeg=b"", n=spec.n), pool, SourceScorer(), RenderSettings()))
    n, k = _sequential(pattern, spec.n, spec.k)
    assert (out.n, out.k) == (n, k)
    assert [t.record.index for t in out.tried] == list(range(n))
    assert out.correctness == pytest.approx(k / n)
    valid = [(loss, i) for i, (ok, loss) in enumerate(pattern[:n]) if ok]
    assert out.selected == (min(valid)[1] if valid else None)


def test_surplus_work_is_cancelled():
    pattern = [(True, 0.5)] * 40
    pool = ShuffledPool(0, size=4)
    spec = JobSpec(n=40, k=2, mcmc_iters=0)
    out = asyncio.run(sample_stage(spec, FixedSampler(pattern), SampleRequest(
        image_jpeg=b"", n=spec.n), pool, SourceScorer(), RenderSettings()))
    assert (out.n, out.k) == (2, 2)
    # a window of 2 x pool size in flight; nothing past the K-th valid one is started
    assert pool.submitted <= 2 * pool.size + spec.k
    assert pool.pending() == 0 or all(t in pool.cancelled for t, _ in pool.queue)


class RandomLossPool(ShuffledPool):
    """Every proposal valid; the image carries a random loss."""

    async def next(self):
        tag, res = await super().next()
        loss = self.rng.random()
        return tag, RenderResult(request_id=res.request_id, valid=True,
                                 jpeg=f"loss={loss}".encode())

    def submit(self, tag, req):
        super().submit(tag, type(req)(request_id=req.request_id, source="VALID"))


def _mcmc_graph():
    node = GraphNode(name="Noise Texture", type="ShaderNodeTexNoise",
                     inputs={"Scale": 5.0, "Detail": 2.0, "Roughness": 0.5, "Distortion": 0.0})
    out = GraphNode(name="Material Output", type="ShaderNodeOutputMaterial")
    return MaterialGraph(nodes=[out, node], links=[
        GraphLink("Noise Texture", "Fac", "Material Output", "Displacement")], blender="5.0.1")


@pytest.mark.parametrize(("p_acc", "chains", "batch"), [(0.05, 1, 1), (1.0, 1, 1), (0.5, 2, 3)])
def test_mcmc_never_returns_worse_than_its_start(p_acc, chains, batch):
    spec = JobSpec(mcmc_iters=30, mcmc_chains=chains, mcmc_batch=batch, p_acc=p_acc, seed=3,
                   mcmc_scheme="paper")
    start = 0.4
    out = asyncio.run(mcmc_stage(spec, _mcmc_graph(), start, b"", RandomLossPool(1),
                                 SourceScorer(), RenderSettings()))
    assert len(out.proposals) == 30
    assert out.best_loss <= start
    assert out.best_loss == min([start] + [p.loss for p in out.proposals if p.accepted])
    if p_acc == 1.0:  # every chosen proposal is accepted, worse or not
        assert all(p.accepted for p in out.proposals if p.chosen)
    assert sorted(p.index for p in out.proposals) == list(range(30))


@pytest.mark.parametrize(("p_acc", "chains", "batch"), [(0.05, 1, 1), (1.0, 1, 1), (0.5, 2, 3)])
def test_fast_mcmc_spends_at_most_its_full_renders(p_acc, chains, batch):
    spec = JobSpec(mcmc_iters=30, mcmc_chains=chains, mcmc_batch=batch, p_acc=p_acc, seed=3,
                   mcmc_scheme="fast")
    start = 0.4
    pool = RandomLossPool(1)
    out = asyncio.run(mcmc_stage(spec, _mcmc_graph(), start, b"", pool, SourceScorer(),
                                 RenderSettings()))
    considered = len(out.proposals) + len(out.screened)
    assert len(out.proposals) <= 30
    assert considered <= 10 * 30
    # the loop ends on one of its two budgets (a step may overshoot the second by a batch)
    assert len(out.proposals) == 30 or considered >= 10 * 30
    assert sorted([p.index for p in out.proposals] + [s.index for s in out.screened]) \
        == list(range(considered))
    assert out.cheap_renders == considered + 1 == pool.submitted - len(out.proposals)
    assert out.best_loss <= start
    assert out.best_loss == min([start] + [p.loss for p in out.proposals if p.accepted])
    if p_acc == 1.0:  # the coin accepts every step: only failures and no-ops are screened
        assert not [s for s in out.screened if s.reason == "worse"]
        assert all(p.accepted for p in out.proposals if p.chosen)
    stats = out.stats()
    assert (stats.considered, stats.full_renders) == (considered, len(out.proposals))

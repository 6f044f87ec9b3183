# SPDX-License-Identifier: GPL-3.0-or-later
"""The pipeline on real Ray actors and real Blender workers: end to end, determinism across
worker counts and executors, a killed render actor, cancellation and resizing."""

from __future__ import annotations

import asyncio
import json
import os
import signal
import time
import uuid

import msgspec
import numpy as np
import pytest
from PIL import Image

from matfarm.actors.pool import LocalRenderPool, RayRenderPool
from matfarm.actors.scorer import LocalScorer, RayScorer
from matfarm.jobs.farm import Farm
from matfarm.jobs.models import JobSpec
from matfarm.jobs.run import run_job
from matfarm.workers.protocol import RenderRequest
from matfarm.workers.supervisor import WorkerSettings
from tests.builders import noise_program, strip_timings
from tests.conftest import HOSTILE, TEST

pytestmark = [pytest.mark.blender, pytest.mark.ray]
FAST = TEST
SPEC = JobSpec(n=6, k=2, mcmc_iters=2, mcmc_batch=2, seed=7, mcmc_scheme="fast")


@pytest.fixture(scope="module")
def ray_cluster():
    from matfarm.cluster.connect import ClusterSettings, connect, disconnect

    info = connect(ClusterSettings(num_cpus=2, render_slots=2))
    yield info
    disconnect()


@pytest.fixture(scope="module")
def image(tmp_path_factory):
    """A synthetic texture (seeded): rough brown blotches on grey."""
    rng = np.random.default_rng(3)
    base = rng.random((16, 16, 1)) * np.array([0.5, 0.35, 0.2]) + 0.25
    img = Image.fromarray((base * 255).astype("uint8")).resize((640, 480), Image.BICUBIC)
    path = tmp_path_factory.mktemp("input") / "texture.png"
    img.save(path)
    return path


@pytest.fixture(scope="module")
def cache(library_cache):
    return library_cache



def _ray_farm(workers, cache, pool_cls=RayRenderPool):
    from matfarm.actors.sampler import SamplerPool

    pool = pool_cls(workers, WorkerSettings(render=FAST), render_threads=1)
    return Farm(pool, lambda m, t: RayScorer(m, t), cache, FAST,
                make_sampler=lambda f, o: SamplerPool(f, 1, o))


def _run(farm, image, out, spec=SPEC):
    try:
        result = asyncio.run(run_job(image, spec, farm, out))
    finally:
        farm.pool.close()
    return result, strip_timings(json.loads((out / "result.json").read_text()))


@pytest.fixture(scope="module")
def reference(ray_cluster, image, cache, tmp_path_factory):
    """The job on Ray with two render actors: (result, result.json without timings, out
    folder). The tests below compare other ways of running it to this one, so each of them
    also passes run alone."""
    out = tmp_path_factory.mktemp("reference")
    result, doc = _run(_ray_farm(2, cache), image, out)
    return result, doc, out


def test_end_to_end_on_ray(reference):
    result, doc, tmp_path = reference
    assert doc["schema_version"] == 1 and doc["metric"] == "appearance"
    assert 1 <= result.n <= SPEC.n and result.k <= SPEC.k
    assert result.correctness == pytest.approx(result.k / result.n)
    stats = result.mcmc_stats
    assert stats.scheme == "fast" and 1 <= stats.full_renders == len(result.mcmc) <= SPEC.mcmc_iters
    assert stats.considered == len(result.mcmc) + len(result.mcmc_screened)
    assert stats.cheap_renders == stats.considered + 1
    # every fully rendered proposal changed the picture (no-ops never reach a full render)
    assert all(p.render_changed for p in result.mcmc if p.valid)
    assert result.best is not None and result.best.loss <= result.best.selected_loss
    for name in ("best.py", "best_vlmaterial.py", "best.jpg", "best.blend", "input.jpg"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert len(list((tmp_path / "candidates").glob("*.py"))) == result.n
    with Image.open(tmp_path / "input.jpg") as img:
        assert img.size == (512, 512)
    assert (tmp_path / "best.py").read_text().startswith("# matfarm: dialect=named")
    # the library sampler fitted the colours of the materials it tried (SPEC.n > top: all 5)
    keys = [f.key for f in result.colour_fits]
    assert len(keys) == 5 and len(set(keys)) == 5
    for fit in result.colour_fits:
        assert fit.params and fit.renders == 5, fit
        assert fit.lab_distance_after <= fit.lab_distance_before, fit
    for c in result.candidates:
        expected = (f"library:{keys[c.index]}+colour" if c.index < 5
                    else f"aug:{keys[(c.index - 5) % 5]}+colour#{SPEC.seed}.{c.index}")
        assert c.origin == expected


def test_the_paper_scheme_renders_every_proposal_at_full_quality(ray_cluster, image, cache,
                                                                 tmp_path):
    spec = msgspec.structs.replace(SPEC, n=3, k=1, mcmc_scheme="paper")
    result, doc = _run(_ray_farm(2, cache), image, tmp_path, spec)
    assert [p.index for p in result.mcmc] == list(range(spec.mcmc_iters))
    assert not result.mcmc_screened and all(p.cheap_loss is None for p in result.mcmc)
    stats = result.mcmc_stats
    assert (stats.scheme, stats.considered, stats.full_renders, stats.cheap_renders) == \
        ("paper", spec.mcmc_iters, spec.mcmc_iters, 0)
    assert stats.render_changed == sum(bool(p.render_changed) for p in result.mcmc)
    assert doc["spec"]["mcmc_scheme"] == "paper"


def test_same_seed_same_result_with_one_worker(reference, image, cache, tmp_path):
    _, doc = _run(_ray_farm(1, cache), image, tmp_path)
    assert doc == reference[1]


def test_in_process_pool_gives_the_same_result(reference, image, cache, tmp_path):
    farm = Farm(LocalRenderPool(2, WorkerSettings(render=FAST)),
                lambda m, t: LocalScorer(m, t), cache, FAST)
    _, doc = _run(farm, image, tmp_path)
    assert doc == reference[1]


class KillingPool(RayRenderPool):
    """Kills the process of a busy render actor after a few results."""

    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self.seen = 0
        self.killed = 0

    async def next(self):
        import ray

        self.seen += 1
        if self.seen == 4 and not self.killed and self._running:
            task = next(iter(self._running.values()))
            pid = ray.get(task.worker.info.remote()).pid
            os.kill(pid, signal.SIGKILL)
            self.killed += 1
        return await super().next()


def test_killed_render_actor_does_not_change_the_result(reference, image, cache, tmp_path):
    farm = _ray_farm(2, cache, KillingPool)
    pool = farm.pool
    _, doc = _run(farm, image, tmp_path)
    assert pool.killed == 1 and pool.stats.replaced >= 1 and pool.stats.retried >= 1
    assert doc == reference[1]


def _req(source, **kw):
    return RenderRequest(request_id=uuid.uuid4().hex, source=source, **kw)


def test_cancel_frees_the_pool(ray_cluster):
    pool = RayRenderPool(2, WorkerSettings(render=FAST), render_threads=1)
    try:
        hang = (HOSTILE / "85_while_true.py").read_text()
        slow = FAST.replace(timeout_s=120.0)
        pool.submit("a", _req(hang, settings=slow))
        pool.submit("b", _req(hang, settings=slow))
        pool.submit("c", _req(hang, settings=slow))  # queued behind the two
        time.sleep(4.0)
        pool.cancel(["a", "b", "c"])
        pool.submit("ok", _req(noise_program(), settings=FAST.replace(resolution=64)))
        start = time.monotonic()
        tag, res = asyncio.run(pool.next())
        assert tag == "ok" and res.jpeg, res.reason  # rendered (64 px: under 12 KB is fine)
        assert time.monotonic() - start < 60  # not the 120 s the hung programs had
        assert pool.pending() == 0
    finally:
        pool.close()


def test_pool_resizes_while_working(ray_cluster):
    pool = RayRenderPool(1, WorkerSettings(render=FAST.replace(resolution=64)),
                         render_threads=1)
    try:
        for i in range(6):
            pool.submit(i, _req(noise_program()))

        async def drain():
            got = []
            while len(got) < 6:
                tag, res = await pool.next()
                got.append((tag, res.error_kind))
                if len(got) == 1:
                    pool.resize(2)
                if len(got) == 4:
                    pool.resize(1)
            return got

        got = asyncio.run(drain())
        assert sorted(t for t, _ in got) == list(range(6))
        assert all(kind in (None, "degenerate") for _, kind in got)
        assert pool.size == 1
    finally:
        pool.close()


def test_run_cli_rejects_bad_input_before_any_work(tmp_path, capsys):
    from matfarm.cli import main

    bad = tmp_path / "notes.png"
    bad.write_text("not an image")
    assert main(["run", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "matfarm run:" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()
    assert main(["run", str(bad), "--k", "5", "--n", "2"]) == 2


def test_result_schema_round_trips(reference):
    from matfarm.jobs.models import JobResult

    doc = dict(reference[1], input="x", timings={}, workers=2)
    msgspec.convert(doc, JobResult)

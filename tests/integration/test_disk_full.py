# SPDX-License-Identifier: GPL-3.0-or-later
"""The artifact disk fills up: a real tmpfs of a few MiB as the artifact root, a real
redis-server, a runner in this process with a real Blender worker. An upload that does not fit
is a 507 that queues nothing and leaves no folder; a job whose outputs do not fit fails with a
clear reason, the runner goes on, and the next job finishes once there is room."""

from __future__ import annotations

import asyncio
import subprocess
import uuid
from pathlib import Path

import pytest

from matfarm.actors.pool import LocalRenderPool
from matfarm.actors.scorer import LocalScorer
from matfarm.actors.shared import SharedPool
from matfarm.api.app import ApiSettings
from matfarm.api.runner import Runner
from matfarm.jobs.farm import Farm
from matfarm.jobs.models import JobSpec
from matfarm.jobs.store import JobStore
from matfarm.workers.supervisor import WorkerSettings
from tests.conftest import TEST
from tests.inprocess import api_client, queued, redis_store  # noqa: F401 - fixture

pytestmark = [pytest.mark.blender]
ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "images" / "brick_variant.jpg"
FAST = TEST
SPEC = JobSpec(n=4, k=2, mcmc_iters=2, seed=5, colour_fit=False)


@pytest.fixture
def small_disk(tmp_path):
    """A 4 MiB tmpfs (root only; skipped where mounting is not allowed)."""
    mount = tmp_path / "artifacts"
    mount.mkdir()
    proc = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", str(mount)],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {proc.stderr.strip()}")
    yield mount
    subprocess.run(["umount", "-l", str(mount)], check=False)


def _fill(mount: Path, leave: int) -> Path:
    """Fill ``mount`` up to ``leave`` free bytes with one file."""
    import os

    filler = mount / "filler"
    filler.unlink(missing_ok=True)
    free = os.statvfs(mount).f_bavail * os.statvfs(mount).f_frsize
    with open(filler, "wb") as f:
        f.write(b"\0" * max(0, free - leave))
    return filler


def _runner(store, cache: Path):
    """A runner on the session's library cache (never the user's ~/.cache/matfarm)."""
    pool = LocalRenderPool(1, WorkerSettings(render=FAST))

    def make_farm(p):
        return Farm(p, lambda m, t: LocalScorer(m, t), cache, FAST)
    return Runner(store, SharedPool(pool), make_farm, max_jobs=1), pool


def test_a_full_artifact_disk_fails_jobs_clearly_and_loses_nothing(redis_store, small_disk,  # noqa: F811
                                                                   library_cache):
    store = JobStore(redis_store.r, small_disk)
    client = api_client(store, ApiSettings())
    token = store.create_token("dora", "user")
    auth = {"Authorization": f"Bearer {token}"}

    filler = _fill(small_disk, leave=8 * 1024)  # the upload (~60 KB) cannot be written
    before = queued(store)
    resp = client.post("/v1/jobs", headers=auth, files={"image": EXAMPLE.read_bytes()},
                       data={"spec": '{"n": 2, "k": 1}'})
    assert resp.status_code == 507 and resp.json()["error"]["code"] == "disk_full", resp.text
    assert queued(store) == before
    assert sorted(p.name for p in small_disk.iterdir()) == ["filler"]  # no half-made folder

    _fill(small_disk, leave=EXAMPLE.stat().st_size + 300 * 1024)  # upload fits, outputs don't
    first, _ = store.create("dora", SPEC, "normal", EXAMPLE.read_bytes(), ".jpg")
    runner, pool = _runner(store, library_cache)
    try:
        asyncio.run(runner.run(asyncio.Event(), until_idle=True))
        failed = store.get(first.id)
        assert failed.state == "failed", failed
        assert failed.error.startswith("the artifact disk is full (No space left on device")

        filler.unlink()  # an operator makes room: the runner goes on with the next job
        second, _ = store.create("dora", SPEC, "normal", EXAMPLE.read_bytes(), ".jpg",
                                 idempotency_key=uuid.uuid4().hex)
        asyncio.run(runner.run(asyncio.Event(), until_idle=True))
    finally:
        pool.close()
    done = store.get(second.id)
    assert done.state == "done", done
    assert (store.folder(second.id) / "best.blend").stat().st_size > 0
    assert store.queue_depth() == {"high": 0, "normal": 0, "low": 0}
    assert store.get(first.id).state == "failed"  # ended once, not retried behind our back

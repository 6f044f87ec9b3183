# SPDX-License-Identifier: GPL-3.0-or-later
"""matfarm on a multi-node Ray cluster on one machine (``ray.cluster_utils.Cluster``: a head
with the scorer slots and three render nodes): actors are placed by resources, and a render
node removed mid-job leaves the job finishing with the result an undisturbed run gives."""

from __future__ import annotations

import asyncio
import json

import pytest

from matfarm.actors.pool import RayRenderPool
from matfarm.actors.scorer import RayScorer
from matfarm.cluster.resources import BLENDER_SLOT, SCORER_SLOT
from matfarm.jobs.farm import Farm
from matfarm.jobs.models import JobSpec
from matfarm.jobs.run import run_job
from matfarm.workers.supervisor import WorkerSettings
from tests.builders import strip_timings
from tests.conftest import TEST

pytestmark = [pytest.mark.blender, pytest.mark.ray]
FAST = TEST
SPEC = JobSpec(n=6, k=2, mcmc_iters=6, mcmc_batch=2, seed=11, colour_fit=False)
EXAMPLE_IMAGE = "examples/images/brick_variant.jpg"


@pytest.fixture(scope="module")
def cluster():
    from ray.cluster_utils import Cluster

    from matfarm.cluster.connect import ClusterSettings, connect, disconnect

    c = Cluster(initialize_head=True, head_node_args={
        "num_cpus": 1, "resources": {SCORER_SLOT: 4},
        "_system_config": {"worker_niceness": 0}})
    render_nodes = [c.add_node(num_cpus=1, resources={BLENDER_SLOT: 1}) for _ in range(3)]
    c.wait_for_nodes()
    info = connect(ClusterSettings(address=c.address))
    yield c, render_nodes, info
    disconnect()
    c.shutdown()


def _farm(cache):
    pool = RayRenderPool(2, WorkerSettings(render=FAST), render_threads=1)
    return Farm(pool, lambda m, t: RayScorer(m, t), cache, FAST)


def _nodes_of(pool):
    import ray

    return [ray.get(a.node_id.remote(), timeout=120) for a in pool.actors()]


def test_pools_are_placed_by_resources_and_survive_a_node_removed_mid_job(cluster, tmp_path,
                                                                          library_cache):
    from pathlib import Path

    c, render_nodes, info = cluster
    assert info.resources[BLENDER_SLOT] == 3 and info.resources[SCORER_SLOT] == 4
    root = Path(__file__).resolve().parents[2]
    # the session's library renders (a cold cache renders all of them first, on this cluster)
    image, cache = root / EXAMPLE_IMAGE, library_cache
    render_ids = {n.node_id for n in render_nodes}

    farm = _farm(cache)
    try:
        placed = _nodes_of(farm.pool)
        assert set(placed) <= render_ids and len(set(placed)) == 2  # one slot per node
        asyncio.run(run_job(image, SPEC, farm, tmp_path / "a"))
    finally:
        farm.pool.close()
    reference = strip_timings(json.loads((tmp_path / "a" / "result.json").read_text()))

    farm = _farm(cache)
    victim_id = _nodes_of(farm.pool)[0]
    victim = next(n for n in render_nodes if n.node_id == victim_id)

    async def disturbed():
        hit = asyncio.Event()

        def progress(event):
            if event.stage == "sampling" and event.tried >= 2:
                hit.set()

        job = asyncio.ensure_future(run_job(image, SPEC, farm, tmp_path / "b", progress))
        await hit.wait()
        await asyncio.to_thread(c.remove_node, victim)  # the raylet and its workers go
        return await job

    try:
        result = asyncio.run(disturbed())
        survivors = _nodes_of(farm.pool)
    finally:
        farm.pool.close()
    assert result.best is not None
    assert strip_timings(json.loads((tmp_path / "b" / "result.json").read_text())) == reference
    assert len(survivors) == 2 and victim_id not in survivors  # replaced on the spare node
    assert set(survivors) <= render_ids


def test_an_embedded_ray_never_joins_another_cluster_on_the_machine(cluster):
    """With a cluster running here (the fixture's), a process asking for an embedded Ray gets
    its own, not the running one (Ray's default would join the latest cluster started)."""
    import subprocess
    import sys

    code = ("import json; from matfarm.cluster.connect import ClusterSettings, connect, "
            "disconnect; info = connect(ClusterSettings(num_cpus=1, render_slots=1)); "
            "print(json.dumps(info.resources)); disconnect()")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    resources = json.loads(proc.stdout.strip().splitlines()[-1])
    assert resources[BLENDER_SLOT] == 1 and resources["CPU"] == 1  # not the fixture's 3 / 4

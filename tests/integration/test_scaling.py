# SPDX-License-Identifier: GPL-3.0-or-later
"""Scaling on real Ray actors and real Blender workers: a pool shrunk while renders are in
flight loses none and runs none twice, and grows again; ``matfarm cluster`` against the
service."""

from __future__ import annotations

import asyncio
import json
import time
import uuid

import pytest

from matfarm.actors.pool import RayRenderPool
from matfarm.workers.protocol import RenderRequest
from matfarm.workers.settings import RenderSettings
from matfarm.workers.supervisor import WorkerSettings
from tests.builders import noise_program

pytestmark = [pytest.mark.blender, pytest.mark.ray]
FAST = RenderSettings(samples=1, threads=1).replace(resolution=64)


@pytest.fixture
def ray_cluster():
    from matfarm.cluster.connect import ClusterSettings, connect, disconnect

    info = connect(ClusterSettings(num_cpus=2, render_slots=2))
    yield info
    disconnect()


def _req() -> RenderRequest:
    return RenderRequest(request_id=uuid.uuid4().hex, source=noise_program(), settings=FAST)


def test_shrinking_drains_busy_workers_and_growing_serves_again(ray_cluster):
    pool = RayRenderPool(2, WorkerSettings(render=FAST), render_threads=1)
    try:
        sent = {i: _req() for i in range(6)}
        for tag, req in sent.items():
            pool.submit(tag, req)

        async def drain(n, shrink_at=None):
            got = []
            while len(got) < n:
                tag, res = await pool.next()
                got.append((tag, res))
                if len(got) == shrink_at:
                    # both workers are mid-render here (the freed one took the next request)
                    assert pool.pending() - len(pool._queue) == 2 and not pool._idle
                    pool.resize(1)
                    assert pool.size == 1 and len(pool._actors) == 2  # one retiring, not killed
            return got

        got = asyncio.run(drain(6, shrink_at=1))
        assert sorted(t for t, _ in got) == list(range(6))  # every render, exactly once
        assert all(res.request_id == sent[t].request_id for t, res in got)
        assert all(res.error_kind in (None, "degenerate") for _, res in got)
        assert (pool.stats.completed, pool.stats.retried, pool.stats.replaced) == (6, 0, 0)
        assert pool.size == 1 and len(pool._actors) == 1  # the retired one left when done

        pool.resize(2)
        for i in range(6, 10):
            pool.submit(i, _req())
        more = asyncio.run(drain(4))
        assert sorted(t for t, _ in more) == list(range(6, 10))
        assert pool.size == 2 and (pool.stats.retried, pool.stats.replaced) == (0, 0)
    finally:
        pool.close()


def _cli(capsys, *argv):
    from matfarm.cli import main

    rc = main(list(argv))
    out = capsys.readouterr()
    assert rc == 0, out.err
    return out.out


def _wait_workers(service, token, n, timeout=120.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        runners = service.request("GET", "/v1/cluster", token).json()["runners"]
        if runners and all(r["workers"] == n for r in runners):
            return runners
        time.sleep(0.5)
    raise TimeoutError(f"the runner did not reach {n} workers: {service.logs()}")


def test_cluster_cli_scales_the_service_and_restores_it(service, capsys):
    token = service.token(role="operator", name="ops")
    common = ["--server", service.url, "--token", token]
    assert service.request("PUT", "/v1/cluster/autoscale", service.token(),
                           json={"min": 1, "max": 2}).status_code == 403
    bad = service.request("PUT", "/v1/cluster/autoscale", token,
                          json={"pool": "render", "min": 3, "max": 2, "enabled": True})
    assert bad.status_code == 422, bad.text
    try:
        _cli(capsys, "cluster", "scale", "--workers", "2", *common)
        _wait_workers(service, token, 2)
        table = _cli(capsys, "cluster", "status", *common)
        assert "workers 2 (desired 2)" in table and "autoscaling of the render pool: off" in table

        _cli(capsys, "cluster", "scale", "--min", "1", "--max", "2", *common)
        state = json.loads(_cli(capsys, "cluster", "status", "--json", *common))
        assert state["autoscale"] == {**state["autoscale"], "pool": "render", "min": 1,
                                      "max": 2, "enabled": True}
        end = time.monotonic() + 30
        while not state["runners"][0].get("autoscale") and time.monotonic() < end:
            time.sleep(0.5)
            state = json.loads(_cli(capsys, "cluster", "status", "--json", *common))
        assert state["runners"][0]["autoscale"]["max"] == 2
    finally:
        _cli(capsys, "cluster", "scale", "--autoscale", "off", "--workers", "1", *common)
    _wait_workers(service, token, 1)
    assert service.request("GET", "/v1/cluster/autoscale", token).json()["enabled"] is False

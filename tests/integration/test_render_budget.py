# SPDX-License-Identifier: GPL-3.0-or-later
"""The service's per-job render-time budget (``MATFARM_JOB_RENDER_BUDGET_S``, jobs/budget.py):
a job that would render for long stops at its budget with the best it has."""

from __future__ import annotations

import asyncio
import json
import shutil
from pathlib import Path

import pytest

from matfarm.jobs.budget import RenderBudget, exhausted
from matfarm.workers.protocol import RenderResult
from tests.service import Service

REPO = Path(__file__).resolve().parents[2]
IMAGE = REPO / "examples" / "images" / "brick_variant.jpg"
BUDGET_S = 6
SPEC = {"n": 40, "k": 40, "mcmc_iters": 60, "preset": "draft", "seed": 2, "colour_fit": False}
"""Unbudgeted, this job renders 40 candidates and 60 proposals (well over a minute here)."""


class _Results:
    """Hands back results with given worker times (isolates the counting)."""

    size, stats = 1, None

    def __init__(self, times: list[float]) -> None:
        self.times = list(times)

    async def next(self):
        tag, t = self.times.pop(0)
        return tag, RenderResult(request_id="r", valid=True, exec_s=t / 2, render_s=t / 2)


def test_the_budget_counts_worker_time_and_tells_once():
    told = []
    pool = RenderBudget(_Results([(("library", "a"), 50.0), (("cand", 0), 1.0),
                                  (("cand", 1), 2.0), (("mcmc", 0), 3.0), (("export", 0), 4.0)]),
                        5.0, lambda used, budget: told.append((used, budget)))
    asyncio.run(pool.next())  # the library's renders are not the job's
    assert pool.used == 0.0
    asyncio.run(pool.next())
    asyncio.run(pool.next())
    assert pool.used == 3.0 and not pool.exhausted and not exhausted(pool)
    asyncio.run(pool.next())
    assert pool.exhausted and exhausted(pool) and not exhausted(pool, 2.0)
    asyncio.run(pool.next())
    assert exhausted(pool, 2.0) and told == [(6.0, 5.0)]
    assert not exhausted(_Results([]))  # an unbudgeted pool is never exhausted
    with pytest.raises(ValueError):
        RenderBudget(_Results([]), 0)


@pytest.mark.blender
@pytest.mark.ray
def test_a_long_job_stops_at_its_render_budget_with_a_result(tmp_path, library_cache):
    if shutil.which("redis-server") is None:
        pytest.skip("redis-server is not installed (scripts/setup.sh --test installs it)")
    svc = Service(tmp_path, env={"MATFARM_CACHE_DIR": str(library_cache),
                                 "MATFARM_JOB_RENDER_BUDGET_S": str(BUDGET_S)})
    try:
        token = svc.token(role="user", name="heavy")
        job = svc.wait(token, svc.submit(token, IMAGE, SPEC), timeout=600)
        assert job["state"] == "done", (job, svc.logs()[-3000:])
        summary = job["summary"]
        assert summary["stopped"] == "render_budget" and summary["render_budget_s"] == BUDGET_S
        result = json.loads(svc.store.folder(job["id"]).joinpath("result.json").read_text())
        assert result["stopped"] == "render_budget"
        used = result["render_used_s"]
        assert used >= BUDGET_S, used
        # it stopped early, but with a result: the best of what it rendered, exported
        assert 1 <= result["k"] and result["n"] < SPEC["n"]
        assert len(result["mcmc"]) < SPEC["mcmc_iters"]
        assert result["best"] is not None and "best.blend" in job["artifacts"]
        # overshoot: at most one round of requests past the budget (here a handful of
        # draft renders of about a second each)
        per_render = used / max(1, result["n"] + len(result["mcmc"]))
        assert used <= BUDGET_S + 2 * max(2, 2 * result["workers"]) * per_render, result
        events = svc.request("GET", f"/v1/jobs/{job['id']}/events", token).text
        assert "event: budget" in events
    finally:
        svc.close()

# SPDX-License-Identifier: GPL-3.0-or-later
"""The service's render-time budgets (jobs/budget.py): a job that would render for long stops
at its budget (``MATFARM_JOB_RENDER_BUDGET_S``) with the best it has; each pipeline run of a
batch gets that budget too, and a batch that has used ``MATFARM_BATCH_RENDER_BUDGET_S`` skips
the items it has not started."""

from __future__ import annotations

import asyncio
import json
import re
import shutil
from pathlib import Path

import pytest

from matfarm.jobs.batch import Ledger, run_items
from matfarm.jobs.budget import RenderBudget, exhausted, shared
from matfarm.workers.protocol import RenderResult
from tests.service import Service

REPO = Path(__file__).resolve().parents[2]
IMAGE = REPO / "examples" / "images" / "brick_variant.jpg"
BUDGET_S = 3
BATCH_S = 2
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


def test_a_batch_budget_looks_through_item_views_and_starts_from_a_checkpoint():
    # a batch's items each wrap their tags in (item key, tag): the library's renders stay
    # shared, an item that happens to be called "library" does not
    assert shared(("library", "brick")) and shared(("walls/a", ("library", "brick")))
    assert not shared(("library", ("cand", 0))) and not shared(("walls/a", ("cand", 0)))
    assert not shared("library") and not shared(())
    pool = RenderBudget(_Results([(("a", ("library", "x")), 9.0), (("library", ("cand", 1)), 1.0)]),
                        5.0, used=3.5)
    asyncio.run(pool.next())
    assert pool.used == 3.5 and not pool.exhausted
    asyncio.run(pool.next())
    assert pool.used == 4.5 and not pool.exhausted


def test_a_spent_batch_skips_the_items_it_has_not_started(tmp_path):
    used = {"s": 0.0}
    started = []

    def work(key):
        async def one():
            started.append(key)
            await asyncio.sleep(0.01)
            used["s"] += 1.0  # each item "renders" one second
            return {"n": 1}
        return one

    items = [(f"i{i}", work(f"i{i}")) for i in range(6)]
    ledger = Ledger(tmp_path)
    seen = []
    outcome = asyncio.run(run_items(items, ledger, 2, lambda e: seen.append(e.fields()),
                                    spent=lambda: used["s"] >= 3.0))
    # two at a time: i0, i1 (2 s), then i2, i3 (4 s: over), the rest skipped
    assert started == ["i0", "i1", "i2", "i3"]
    assert (outcome.done, outcome.failed, outcome.skipped, outcome.total) == (4, 0, 2, 6)
    assert sorted(ledger.entries) == started  # skipped items are not in the ledger
    assert [i["item"] for i in seen if i.get("state") == "skipped"] == ["i4", "i5"]
    # run again with room in the budget: only the skipped items run
    started.clear()
    again = asyncio.run(run_items(items, Ledger(tmp_path), 2, spent=lambda: False))
    assert started == ["i4", "i5"] and (again.resumed, again.done, again.skipped) == (4, 6, 0)


@pytest.fixture(scope="module")
def budgeted(tmp_path_factory, library_cache):
    """A service whose jobs may render BUDGET_S worker seconds, batches BATCH_S in all."""
    if shutil.which("redis-server") is None:
        pytest.skip("redis-server is not installed (scripts/setup.sh --test installs it)")
    svc = Service(tmp_path_factory.mktemp("budget"), env={
        "MATFARM_CACHE_DIR": str(library_cache), "MATFARM_JOB_RENDER_BUDGET_S": str(BUDGET_S),
        "MATFARM_BATCH_RENDER_BUDGET_S": str(BATCH_S)})
    try:
        yield svc
    finally:
        svc.close()


@pytest.mark.blender
@pytest.mark.ray
def test_a_long_job_stops_at_its_render_budget_with_a_result(budgeted):
    svc = budgeted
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


@pytest.mark.blender
@pytest.mark.ray
def test_a_batch_budgets_each_run_and_skips_what_it_cannot_afford(budgeted):
    svc = budgeted
    token = svc.token(role="user", name="bulk")
    files = [("files", (f"walls/w{i}.jpg", IMAGE.read_bytes(), "image/jpeg")) for i in range(4)]
    spec = {"configs": [{"name": "long", "spec": {**SPEC, "mcmc_iters": 0}}]}
    resp = svc.request("POST", "/v1/batches", token, files=files,
                       data={"kind": "eval", "spec": json.dumps(spec)})
    assert resp.status_code == 201, resp.text
    done = svc.wait(token, resp.json()["id"], timeout=600)
    assert done["state"] == "done", (done, svc.logs()[-3000:])
    summary = done["summary"]
    # the runner has one worker, so items run two at a time: the first two use the batch's
    # budget (each one stopping at its own), the other two are skipped
    assert summary["stopped"] == "render_budget" and summary["render_budget_s"] == BATCH_S
    assert (summary["done"], summary["skipped"], summary["failed"]) == (2, 2, 0), summary
    assert summary["render_used_s"] >= BATCH_S
    out = svc.store.folder(done["id"]) / "output"
    ran = sorted(p.parent.name for p in out.glob("runs/long/walls/*/result.json"))
    assert len(ran) == 2
    for name in ran:
        result = json.loads((out / "runs" / "long" / "walls" / name / "result.json").read_text())
        assert result["stopped"] == "render_budget" and result["render_budget_s"] == BUDGET_S
        assert result["n"] < SPEC["n"] and result["best"] is not None
    ledger = [json.loads(line) for line in (out / "state.jsonl").read_text().splitlines()]
    assert sorted(e["item"].split("/")[-1] for e in ledger) == ran
    events = svc.request("GET", f"/v1/jobs/{done['id']}/events", token).text
    assert "event: budget" in events and re.search(r'"scope":\s*"batch"', events)

# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm eval`` on real Ray actors and Blender workers: reports consistent with the runs'
result.json files, the oracle row, a bad image recorded while the rest goes on, resume after
an interruption, and the command line."""

from __future__ import annotations

import asyncio
import csv
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from matfarm.actors.pool import LocalRenderPool, RayRenderPool
from matfarm.actors.scorer import LocalScorer, RayScorer
from matfarm.jobs.evaluate import EvalConfig, EvalSpec, config_spec, evaluate, load_dataset
from matfarm.jobs.farm import Farm
from matfarm.jobs.models import JobSpec
from matfarm.workers.supervisor import WorkerSettings
from tests.conftest import TEST

pytestmark = [pytest.mark.blender, pytest.mark.ray]
ROOT = Path(__file__).resolve().parents[2]
FAST = TEST
GT = ROOT / "materials" / "library" / "brick" / "red_brick_running_bond.py"
BASE = JobSpec(seed=3, colour_fit=False)  # colour fitting is tested in test_pipeline
SPEC = EvalSpec(configs=[config_spec(BASE, "lib:n=3,k=1,mcmc_iters=2"),
                         config_spec(BASE, "lib-nomcmc:n=2,k=1,mcmc=off")],
                metrics=["style", "swd", "clip"], top=2)
TIMES = {"time_s", "time_mcmc_s"}


@pytest.fixture(scope="module")
def ray_cluster():
    from matfarm.cluster.connect import ClusterSettings, connect, disconnect

    info = connect(ClusterSettings(num_cpus=2, render_slots=2, scorer_slots=4))
    yield info
    disconnect()


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    """Two images (one with a ground-truth program, in a subfolder) and one that is not an
    image, in a manifest."""
    root = tmp_path_factory.mktemp("dataset")
    (root / "walls").mkdir()
    shutil.copy(ROOT / "examples" / "images" / "brick_variant.jpg", root / "walls" / "b.jpg")
    rng = np.random.default_rng(5)
    blotches = rng.random((12, 12, 1)) * np.array([0.4, 0.3, 0.25]) + 0.3
    Image.fromarray((blotches * 255).astype("uint8")).resize((600, 400), Image.BICUBIC) \
        .save(root / "stone.png")
    (root / "broken.jpg").write_text("not an image")
    lines = [{"image": "walls/b.jpg", "program": str(GT), "tags": ["brick"]},
             {"image": "stone.png", "id": "stone"},
             {"image": "broken.jpg", "id": "broken"}]
    manifest = root / "manifest.jsonl"
    manifest.write_text("".join(json.dumps(line) + "\n" for line in lines))
    return manifest


@pytest.fixture(scope="module")
def cache(library_cache):
    return library_cache


def _farm(cache, workers=2):
    pool = RayRenderPool(workers, WorkerSettings(render=FAST), render_threads=1)
    return Farm(pool, lambda m, t: RayScorer(m, t), cache, FAST)


def _evaluate(dataset, cache, out, spec=SPEC):
    farm = _farm(cache)
    try:
        return asyncio.run(evaluate(dataset, spec, farm, out, parallel=3))
    finally:
        farm.pool.close()


def _csv_rows(out):
    with open(out / "metrics.csv", newline="") as f:
        return list(csv.DictReader(f))


def _stable(rows):
    return [{k: v for k, v in r.items() if k not in TIMES} for r in rows]


@pytest.fixture(scope="module")
def uninterrupted(ray_cluster, dataset, cache, tmp_path_factory):
    """The whole evaluation on Ray, uninterrupted: (summary, out folder). The resumed and
    in-process runs below are compared to it (each test also passes run alone)."""
    out = tmp_path_factory.mktemp("uninterrupted") / "eval"
    return _evaluate(dataset, cache, out), out


def test_report_agrees_with_the_runs(uninterrupted):
    summary, out = uninterrupted
    assert summary["items"] == 3 and summary["runs"] == 7  # 3 images x 2 configs + 1 oracle
    assert summary["failed"] == 2 and summary["done"] == 5  # the broken image, per config
    rows = _csv_rows(out)
    by = {(r["config"], r["id"]): r for r in rows}
    assert by[("lib", "broken")]["state"] == "failed"
    assert "not a readable image" in by[("lib", "broken")]["error"]
    metric_cols = [c for c in rows[0] if c.startswith("swd") and "before" not in c]
    assert metric_cols == ["swd-pyramid"]  # the name of what ran, not the alias
    assert not any(c.startswith(("style", "clip")) for c in rows[0])  # no weights here
    from matfarm.scoring import Scorer

    for (config, item), row in by.items():
        if row["state"] != "done" or config == "oracle":
            continue
        folder = out / "runs" / config / item
        result = json.loads((folder / "result.json").read_text())
        assert int(row["n"]) == result["n"] and int(row["k"]) == result["k"]
        assert float(row["correctness"]) == pytest.approx(result["correctness"])
        assert row["metric"] == result["metric"] == "appearance"
        assert float(row["best_loss"]) == pytest.approx(result["best"]["loss"])
        assert float(row["selected_loss"]) == pytest.approx(result["best"]["selected_loss"])
        assert int(row["mcmc"]) == len(result["mcmc"])
        again = Scorer("swd", Image.open(folder / "input.jpg").convert("RGB")).score(
            [Image.open(folder / "best.jpg").convert("RGB")])
        assert float(row["swd-pyramid"]) == pytest.approx(again.values[0], rel=1e-5)
        if config == "lib-nomcmc":  # no MCMC: the best is the selected candidate
            assert row["swd-pyramid"] == row["swd-pyramid before MCMC"]
    oracle = by[("oracle", "walls/b")]
    assert oracle["state"] == "done" and float(oracle["correctness"]) == 1.0
    oracle_render = out / "runs" / "oracle" / "walls" / "b" / "render.jpg"
    assert oracle_render.stat().st_size >= FAST.min_jpeg_bytes
    assert not list(out.rglob(".renders"))  # kept renders go once a run is done

    report = (out / "report.md").read_text()
    table = {m[0].strip(): [c.strip() for c in m[1:]] for m in
             (line.strip("|").split("|") for line in report.splitlines()
              if line.startswith("| ") and "---" not in line)}
    assert list(table) == ["Method", "lib", "lib (before MCMC)", "lib-nomcmc", "oracle"]
    assert table["Method"][0] == "swd-pyramid ↓"
    done = [r for r in rows if r["config"] == "lib" and r["state"] == "done"]
    mean = np.mean([float(r["swd-pyramid"]) for r in done])
    assert float(table["lib"][0]) == pytest.approx(mean, rel=1e-3)
    before = np.mean([float(r["swd-pyramid before MCMC"]) for r in done])
    assert float(table["lib (before MCMC)"][0]) == pytest.approx(before, rel=1e-3)
    assert table["lib"][-1] == "2/3 (1 failed)" and table["oracle"][-1] == "1/1"
    assert "style: VGG19 weights not found" in report and "- clip:" in report

    page = (out / "report.html").read_text()
    sources = re.findall(r'src="([^"]+)"', page)
    assert len(sources) >= 10 and all((out / s).is_file() for s in sources)
    assert "runs/oracle/walls/b/render.jpg" in sources


def test_interrupted_evaluation_resumes(uninterrupted, dataset, cache, tmp_path):
    out = tmp_path / "eval"

    async def interrupted():
        farm = _farm(cache)
        task = asyncio.ensure_future(evaluate(dataset, SPEC, farm, out, parallel=3))
        try:
            ledger = out / "state.jsonl"
            while not (ledger.exists() and
                       sum(1 for x in ledger.read_text().splitlines()
                           if '"done"' in x) >= 2):
                await asyncio.sleep(0.2)
                assert not task.done(), "the evaluation ended before it was interrupted"
            task.cancel()
            with pytest.raises(asyncio.CancelledError):
                await task
        finally:
            farm.pool.close()

    asyncio.run(interrupted())
    first = [json.loads(x) for x in (out / "state.jsonl").read_text().splitlines()]
    kept = {e["item"]: (out / "runs" / e["item"] / "result.json").stat().st_mtime_ns
            for e in first if e["state"] == "done" and not e["item"].startswith("oracle")}
    summary = _evaluate(dataset, cache, out)
    assert summary["resumed"] == len(first) and summary["resumed"] < 7
    lines = [json.loads(x) for x in (out / "state.jsonl").read_text().splitlines()]
    assert sorted(e["item"] for e in lines) == sorted({e["item"] for e in lines})  # once each
    for item, mtime in kept.items():  # finished runs were not redone
        assert (out / "runs" / item / "result.json").stat().st_mtime_ns == mtime
    assert _stable(_csv_rows(out)) == _stable(_csv_rows(uninterrupted[1]))


def test_eval_spec_refuses_bad_configurations(dataset):
    from matfarm.errors import InputError

    with pytest.raises(InputError, match="unique"):
        EvalSpec(configs=[EvalConfig(name="a"), EvalConfig(name="a")]).check()
    with pytest.raises(InputError, match="oracle"):
        EvalSpec(configs=[EvalConfig(name="oracle")]).check()
    with pytest.raises(InputError, match="unknown job setting"):
        config_spec(JobSpec(), "x:bogus=1")
    with pytest.raises(InputError, match="k must be"):
        EvalSpec(configs=[config_spec(JobSpec(), "x:n=2,k=5")]).check()
    tight = config_spec(JobSpec(), "t:protocol=tight,mcmc=off").spec
    assert (tight.n, tight.k, tight.mcmc_iters) == (20, 4, 0)
    bad = dataset.parent / "bad.jsonl"
    bad.write_text('{"image": "stone.png"}\n{oops\n')
    with pytest.raises(InputError, match=r"bad.jsonl:2: not JSON"):
        load_dataset(bad)
    assert [i.id for i in load_dataset(dataset)] == ["walls/b", "stone", "broken"]


def test_eval_command_line(cache, tmp_path, monkeypatch):
    images = tmp_path / "images"
    images.mkdir()
    shutil.copy(ROOT / "examples" / "images" / "brick_variant.jpg", images / "brick.jpg")
    cmd = [sys.executable, "-m", "matfarm.cli", "eval", str(images), "--out",
           str(tmp_path / "out"), "--local", "--workers", "1", "--protocol", "tight",
           "--config", "quick:n=2,k=1,mcmc=off", "--eval-metrics", "swd", "--preset", "draft"]
    env = {"MATFARM_CACHE_DIR": str(cache)}
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600,
                          env={**os.environ, **env})
    assert proc.returncode == 0, proc.stderr
    assert "| quick |" in proc.stdout and "report:" in proc.stdout
    assert (tmp_path / "out" / "runs" / "quick" / "brick" / "best.blend").is_file()
    bad = subprocess.run([*cmd[:4], str(tmp_path / "missing"), *cmd[5:]],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and "no such folder or manifest" in bad.stderr


def test_local_farm_runs_items_side_by_side(uninterrupted, dataset, cache, tmp_path):
    """Items of a batch share one pool without mixing their renders (in-process workers)."""
    pool = LocalRenderPool(2, WorkerSettings(render=FAST))
    farm = Farm(pool, lambda m, t: LocalScorer(m, t), cache, FAST)
    spec = EvalSpec(configs=[config_spec(BASE, "a:n=3,k=1,mcmc_iters=2")],
                    metrics=["swd"])
    try:
        summary = asyncio.run(evaluate(dataset, spec, farm, tmp_path / "e", parallel=4))
    finally:
        pool.close()
    assert summary["done"] == 3 and summary["failed"] == 1
    rows = {(r["config"], r["id"]): r for r in _csv_rows(tmp_path / "e")}
    ray_rows = {(r["config"], r["id"]): r for r in _csv_rows(uninterrupted[1])}
    assert rows[("a", "stone")]["state"] == "done"
    # same seed and spec as the Ray run's "lib": the same results
    for key in ("selected_loss", "best_loss", "swd-pyramid"):
        assert rows[("a", "stone")][key] == ray_rows[("lib", "stone")][key]

# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm augment`` (jobs/augment.py): the trial judgement and the split on synthetic data,
then real renders: a batch on Ray with a broken program among good ones, every output program
rendered again, a resume after interruption on one in-process worker that ends like the
uninterrupted two-worker run, and the command line once with ``--local``."""

from __future__ import annotations

import asyncio
import io
import json
import shutil
import subprocess
import sys
import uuid
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from matfarm.actors.pool import LocalRenderPool, RayRenderPool
from matfarm.errors import InputError
from matfarm.jobs.augment import (
    HUMAN,
    AugmentSpec,
    Trials,
    augment,
    material_key,
    split_materials,
)
from matfarm.jobs.farm import Farm
from matfarm.materials.tokens import EstimatedCounter
from matfarm.workers.protocol import RenderRequest, RenderResult
from matfarm.workers.settings import RenderSettings
from matfarm.workers.supervisor import WorkerSettings

ROOT = Path(__file__).resolve().parents[2]
CORPUS_33 = ROOT / "tests" / "corpus" / "compat33"
FAST = RenderSettings(samples=1, threads=1)  # 512x512: the 12 KB rule needs the full size
SPEC = AugmentSpec(variants=2, max_trials=5, seed=3, split=(0.34, 0.33, 0.33))
GOOD = [ROOT / "materials" / "library" / "brick" / "red_brick_running_bond.py",  # named
        CORPUS_33 / "01_red_brick_wall.py", CORPUS_33 / "03_white_marble.py"]  # VLMaterial 3.3
BROKEN = "import bpy\n\ndef shader_material(material):\n    nodes = material.node_tree.nodes\n" \
         "    nodes.new('ShaderNodeNoSuchNode')\n"


# -- no Blender: the judgement and the split ------------------------------------------------

def _jpeg(seed: int, smooth: int = 1) -> bytes:
    rng = np.random.default_rng(seed)
    small = (rng.random((512 // smooth, 512 // smooth, 3)) * 255).astype("uint8")
    buf = io.BytesIO()
    Image.fromarray(small).resize((512, 512)).save(buf, "JPEG", quality=90)
    return buf.getvalue()


def _res(jpeg: bytes = b"", valid: bool = True, kind: str | None = None) -> RenderResult:
    return RenderResult(request_id="x", valid=valid, error_kind=kind, jpeg=jpeg,
                        jpeg_bytes=len(jpeg))


def test_trials_are_judged_in_order_with_every_rejection_reason():
    noise = _jpeg(1)
    spec = AugmentSpec(variants=3, max_trials=8)
    t = Trials(spec, orig_bytes=len(noise))
    assert t.min_jpeg == max(12000, int(np.ceil(0.4 * len(noise))))
    assert t.judge(0, "", 0, None) == "tokens"
    assert t.judge(1, "a", 10, _res(noise)) == "accepted"
    assert t.judge(2, "b", 10, _res(noise)) == "duplicate"
    assert t.judge(3, "c", 10, _res(valid=False, kind="runtime")) == "invalid:runtime"
    assert t.judge(4, "d", 10, _res(_jpeg(2, smooth=64))) == "small"  # smooth: a small JPEG
    with pytest.raises(ValueError):
        t.judge(6, "e", 10, _res(_jpeg(3)))
    assert t.judge(5, "e", 10, _res(_jpeg(3))) == "accepted"
    assert t.judge(6, "f", 10, _res(_jpeg(4))) == "accepted"
    assert t.finished and not t.aborted_early
    assert [a.trial for a in t.accepted] == [1, 5, 6]
    assert t.stats()["rejected"] == {"duplicate": 1, "invalid:runtime": 1, "small": 1,
                                     "tokens": 1}


def test_a_material_is_given_up_after_the_early_trials():
    spec = AugmentSpec(variants=4, max_trials=8, early_trials=3)  # needs 16 / 8 = 2 by then
    t = Trials(spec, orig_bytes=20000)
    t.judge(0, "a", 1, _res(_jpeg(5)))
    t.judge(1, "", 0, None)
    assert not t.finished
    t.judge(2, "", 0, None)
    assert t.finished and t.aborted_early and t.stats()["trials"] == 3
    ok = Trials(spec, orig_bytes=20000)
    for i in range(3):
        ok.judge(i, "a", 1, _res(_jpeg(10 + i)))
    assert not ok.finished and not ok.aborted_early


def test_split_is_seeded_by_material_and_protects_node_types():
    types = {f"m{i:02d}": ["Output", "Principled"] for i in range(40)}
    types["m07"] = ["Output", "Principled", "Rare"]
    spec = AugmentSpec()
    split = split_materials(types, spec)
    assert split == split_materials(dict(reversed(types.items())), spec)
    assert split["m07"] == "train"
    counts = {s: list(split.values()).count(s) for s in ("train", "val", "test")}
    assert 3 <= counts["val"] + counts["test"] <= 4 and counts["train"] >= 36  # 2 + 2 cut
    assert split_materials({"only": ["Output"]}, spec) == {"only": "train"}


def test_spec_check_and_a_stable_material_key():
    with pytest.raises(InputError, match="variants"):
        AugmentSpec(variants=0).check()
    with pytest.raises(InputError, match="split"):
        AugmentSpec(split=(0.5, 0.5, 0.5)).check()
    with pytest.raises(InputError, match="preset"):
        AugmentSpec(preset="nope").check()
    assert material_key("brick/red") == 0x2DC9A9E5C6212303  # SHA-256, not the salted hash()


# -- real renders -----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def programs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("programs")
    for path in GOOD:
        shutil.copy(path, folder / path.name)
    (folder / "sub").mkdir()
    (folder / "sub" / "broken.py").write_text(BROKEN)
    return folder


def _farm(pool):
    return Farm(pool, None, Path("/nonexistent"), FAST)


def _augment(pool, programs, out, **kw):
    return asyncio.run(augment([programs], SPEC, _farm(pool), out,
                               counter=EstimatedCounter(), **kw))


def _lines(path):
    return [json.loads(x) for x in path.read_text().splitlines()]


def _outputs(out):
    """Everything a run leaves that must not depend on workers, pool kind or interruption."""
    files = {p.relative_to(out).as_posix(): p.read_bytes()
             for p in sorted((out / "data").rglob("*")) if p.is_file()}
    summary = json.loads((out / "summary.json").read_text())
    summary.pop("resumed")
    jsonl = {name: (out / name).read_text() for name in
             ("manifest.jsonl", "train.jsonl", "val.jsonl", "test.jsonl")}
    return files, summary, jsonl


@pytest.fixture(scope="module")
def ray_run(ray_cluster, programs, tmp_path_factory):
    """The augmentation on Ray with two render actors, uninterrupted: (summary, out folder).
    The other runs below are compared to it (each test also passes run alone)."""
    out = tmp_path_factory.mktemp("ray")
    pool = RayRenderPool(2, WorkerSettings(render=FAST), render_threads=1)
    try:
        summary = _augment(pool, programs, out)
    finally:
        pool.close()
    return summary, out


@pytest.fixture(scope="module")
def ray_cluster():
    from matfarm.cluster.connect import ClusterSettings, connect, disconnect

    info = connect(ClusterSettings(num_cpus=2, render_slots=2))
    yield info
    disconnect()


@pytest.mark.blender
@pytest.mark.ray
def test_augment_on_ray_with_a_broken_program(ray_run):
    summary, out = ray_run
    assert summary["materials"] == 4 and summary["done"] == 3 and summary["failed"] == 1
    assert "not valid" in summary["failures"]["sub/broken"]
    assert summary["token_counter"] == "estimate" and not summary["token_counter_exact"]
    ledger = _lines(out / "state.jsonl")
    assert sorted(e["item"] for e in ledger) == ["01_red_brick_wall", "03_white_marble",
                                                 "red_brick_running_bond", "sub/broken"]
    manifest = _lines(out / "manifest.jsonl")
    by_split = {s: _lines(out / f"{s}.jsonl") for s in ("train", "val", "test")}
    assert sum(len(v) for v in by_split.values()) == len(manifest)
    assert summary["lines"] == {s: len(v) for s, v in by_split.items()}
    material_split = {}
    for rec in manifest:
        assert material_split.setdefault(rec["material"], rec["split"]) == rec["split"]
        assert rec in by_split[rec["split"]]
        assert rec["conversations"][0] == {"from": "human", "value": HUMAN}
        gpt = rec["conversations"][1]
        assert gpt["from"] == "gpt" and gpt["value"].startswith("```python\nimport bpy\n")
        assert gpt["value"].endswith("```") and "def shader_material(" in gpt["value"]
        code = (out / rec["image"]).with_suffix(".py").read_text()
        assert gpt["value"] == "```python\n" + code + "```"
        assert (out / rec["image"]).stat().st_size >= 12000
        assert rec["tokens"] <= SPEC.token_budget
        assert rec["id"] == rec["image"][len("data/"):-len(".jpg")]
    train_types = {t for m, s in material_split.items() if s == "train"
                   for t in summary["per_material"][m]["node_types"]}
    all_types = {t for e in summary["per_material"].values() for t in e["node_types"]}
    assert all_types <= train_types
    for material, stats in summary["per_material"].items():
        folder = out / "data" / material
        names = sorted(p.name for p in folder.iterdir())
        n = stats["variants"]
        assert names == sorted(["orig.jpg", "orig.py"] + [f"var_{k:05d}.{x}" for k in range(n)
                                                         for x in ("jpg", "py")])
        assert n == stats["accepted"] == len(stats["accepted_trials"]) <= SPEC.variants
        assert stats["trials"] == n + sum(stats["rejected"].values()) <= SPEC.max_trials
        assert sum(1 for r in manifest if r["material"] == material) == n + 1
    assert summary["variations"] == sum(e["variants"] for e in summary["per_material"].values())
    assert summary["variations"] >= 4  # these materials vary well: most trials are accepted
    assert not (out / ".partial").exists() and not (out / "data" / "sub").exists()


@pytest.mark.blender
@pytest.mark.ray
def test_every_output_program_renders_valid_again(ray_run):
    out = ray_run[1]
    paths = sorted((out / "data").rglob("*.py"))
    pool = LocalRenderPool(2, WorkerSettings(render=FAST))

    async def render_all():
        for i, p in enumerate(paths):
            pool.submit(i, RenderRequest(request_id=uuid.uuid4().hex, source=p.read_text(),
                                         settings=FAST, dialect="3.3"))
        return dict([await pool.next() for _ in paths])

    try:
        results = asyncio.run(render_all())
    finally:
        pool.close()
    for i, p in enumerate(paths):
        res = results[i]
        assert res.valid, (p, res.error_kind, res.reason)
        assert p.read_text().startswith("import bpy\n")  # the vlmaterial dialect, no header
        assert res.jpeg == p.with_suffix(".jpg").read_bytes(), p  # the image is its render


def _cancel_after_first_done(pool, programs, out):
    async def main():
        task = asyncio.create_task(augment([programs], SPEC, _farm(pool), out,
                                           counter=EstimatedCounter()))
        ledger = out / "state.jsonl"
        while not task.done():
            await asyncio.sleep(0.2)
            if ledger.exists() and '"done"' in ledger.read_text():
                task.cancel()
                break
        with pytest.raises(asyncio.CancelledError):
            await task

    asyncio.run(main())


@pytest.mark.blender
@pytest.mark.ray
def test_resume_redoes_nothing_and_ends_like_an_uninterrupted_run(ray_run, programs, tmp_path):
    pool = LocalRenderPool(1, WorkerSettings(render=FAST))
    try:
        _cancel_after_first_done(pool, programs, tmp_path)
        first = [e for e in _lines(tmp_path / "state.jsonl")]
        done = [e["item"] for e in first if e["state"] == "done"]
        assert done and len(first) < 4 and not (tmp_path / "summary.json").exists()
        kept = {p: (p.stat().st_ino, p.stat().st_mtime_ns)
                for m in done for p in (tmp_path / "data" / m).iterdir()}
        summary = _augment(pool, programs, tmp_path)
    finally:
        pool.close()
    assert summary["resumed"] == len(first)
    assert {p: (p.stat().st_ino, p.stat().st_mtime_ns) for p in kept} == kept
    ledger = _lines(tmp_path / "state.jsonl")
    assert len(ledger) == len({e["item"] for e in ledger}) == 4
    # the same outputs as two Ray workers without interruption
    files, summary_ray, jsonl = _outputs(ray_run[1])
    got_files, got_summary, got_jsonl = _outputs(tmp_path)
    assert sorted(got_files) == sorted(files)
    assert got_files == files  # programs and (deterministic) renders, byte for byte
    assert got_summary == summary_ray and got_jsonl == jsonl


@pytest.mark.blender
def test_an_original_over_the_token_budget_fails_and_the_manifests_are_still_written(tmp_path):
    pool = LocalRenderPool(1, WorkerSettings(render=FAST))
    spec = AugmentSpec(variants=1, max_trials=1, token_budget=100)
    try:
        summary = asyncio.run(augment([GOOD[1]], spec, _farm(pool), tmp_path,
                                      counter=EstimatedCounter()))
    finally:
        pool.close()
    assert summary["done"] == 0 and summary["failed"] == 1
    assert "over the 100 budget" in summary["failures"]["01_red_brick_wall"]
    assert (tmp_path / "manifest.jsonl").read_text() == ""
    assert not (tmp_path / "data").exists()


def test_cli_rejects_bad_arguments_before_any_work(tmp_path, capsys):
    from matfarm.cli import main

    assert main(["augment", str(tmp_path / "missing"), "--out", str(tmp_path / "o")]) == 2
    assert "matfarm augment:" in capsys.readouterr().err
    assert main(["augment", str(GOOD[1]), "--variants", "0", "--out", str(tmp_path / "o")]) == 2
    assert not (tmp_path / "o").exists()


@pytest.mark.blender
def test_cli_end_to_end_local(programs, tmp_path):
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "matfarm.cli", "augment", str(programs / GOOD[1].name),
           str(programs / "sub"), "--variants", "1", "--max-trials", "2", "--out", str(out),
           "--local", "--workers", "1", "--preset", "draft", "--seed", "5"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert proc.returncode == 1, proc.stderr  # the broken program failed, the other did not
    assert "broken failed" in proc.stderr
    assert "token counter" in proc.stdout and str(out) in proc.stdout
    summary = json.loads((out / "summary.json").read_text())
    assert summary["done"] == 1 and summary["failed"] == 1
    assert summary["spec"]["preset"] == "draft" and summary["spec"]["seed"] == 5
    manifest = _lines(out / "manifest.jsonl")
    assert len(manifest) == 1 + summary["variations"] and {r["split"] for r in manifest} == \
        {"train"}
    assert (out / "data" / "01_red_brick_wall" / "orig.jpg").stat().st_size >= 12000

# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm library build``: images and programs into a Blender asset library, read back with
Blender; a failing input recorded while the rest builds; an interrupted build resumed to the
library an uninterrupted one gives; the CLI end to end."""

from __future__ import annotations

import asyncio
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

from matfarm.actors.pool import LocalRenderPool
from matfarm.actors.scorer import LocalScorer
from matfarm.jobs.asset_library import (
    CATS_FILE,
    LibrarySpec,
    build_library,
    catalog_uuid,
    read_cats,
    read_library,
)
from matfarm.jobs.farm import Farm
from matfarm.jobs.models import JobSpec
from matfarm.workers.supervisor import WorkerSettings
from tests.conftest import TEST

pytestmark = [pytest.mark.blender]
ROOT = Path(__file__).resolve().parents[2]
FAST = TEST  # the test preset: its own threshold gives the default's validity verdicts
SPEC = LibrarySpec(job=JobSpec(n=3, k=1, mcmc_iters=2, seed=5, colour_fit=False), variants=1,
                   tags=["test lib"], author="Ada", license="CC-BY-4.0",
                   copyright="(c) 2025 Ada")
USER_BRICKS = "0b7c1a52-3d2e-4f00-9a61-1234567890ab"
USER_CATS = f"""# a catalog file the user's Blender wrote
VERSION 1
{USER_BRICKS}:bricks:bricks
11111111-2222-4333-8444-555555555555:Mine/Stuff:Mine-Stuff
"""
RAISES = ("import bpy\n\ndef shader_material(material):\n"
          "    noise = material.node_tree.nodes.new('ShaderNodeTexNoise')\n"
          "    noise.inputs['BrokenOnPurpose'].default_value = 1.0\n")
ODD_IMAGE = "old & <red> brick.jpg"


@pytest.fixture(scope="module")
def cache(library_cache):
    """The session's library-sampler cache (the shipped materials render once)."""
    return library_cache


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """in/bricks/<odd name>.jpg, in/stone/wall/slate.png, in/broken.jpg (not an image);
    progs/red_brick_running_bond.py (named), progs/red_bricks_blender33.py (3.3),
    progs/bad/raises.py; cli/stone/cleft_slate.py."""
    root = tmp_path_factory.mktemp("inputs")
    (root / "in/bricks").mkdir(parents=True)
    (root / "in/stone/wall").mkdir(parents=True)
    shutil.copy(ROOT / "examples/images/brick_variant.jpg", root / "in/bricks" / ODD_IMAGE)
    rng = np.random.default_rng(3)
    base = rng.random((16, 16, 1)) * np.array([0.3, 0.3, 0.35]) + 0.3
    Image.fromarray((base * 255).astype("uint8")).resize((600, 400), Image.BICUBIC).save(
        root / "in/stone/wall/slate.png")
    (root / "in/broken.jpg").write_bytes(b"this is not a JPEG")
    (root / "progs/bad").mkdir(parents=True)
    shutil.copy(ROOT / "materials/library/brick/red_brick_running_bond.py", root / "progs")
    shutil.copy(ROOT / "examples/red_bricks_blender33.py", root / "progs")
    (root / "progs/bad/raises.py").write_text(RAISES)
    (root / "cli/stone").mkdir(parents=True)
    shutil.copy(ROOT / "materials/library/stone/cleft_slate.py", root / "cli/stone")
    return root


def _paths(inputs):
    return [inputs / "in", inputs / "progs/red_brick_running_bond.py",
            inputs / "progs/red_bricks_blender33.py", inputs / "progs/bad"]


def _local_farm(cache, workers=2):
    return Farm(LocalRenderPool(workers, WorkerSettings(render=FAST)),
                lambda m, t: LocalScorer(m, t), cache, FAST)


def _new_library(path):
    path.mkdir()
    (path / CATS_FILE).write_text(USER_CATS)
    return path


@pytest.fixture(scope="module")
def built(inputs, cache, tmp_path_factory):
    """The uninterrupted build, on Ray (two render actors)."""
    from matfarm.actors.pool import RayRenderPool
    from matfarm.actors.sampler import SamplerPool
    from matfarm.actors.scorer import RayScorer
    from matfarm.cluster.connect import ClusterSettings, connect, disconnect

    out = _new_library(tmp_path_factory.mktemp("lib") / "library")
    connect(ClusterSettings(num_cpus=2, render_slots=2, scorer_slots=2))
    try:
        farm = Farm(RayRenderPool(2, WorkerSettings(render=FAST), render_threads=1),
                    lambda m, t: RayScorer(m, t), cache, FAST,
                    make_sampler=lambda f, o: SamplerPool(f, 1, o))
        try:
            summary = asyncio.run(build_library(_paths(inputs), SPEC, farm, out))
        finally:
            farm.pool.close()
    finally:
        disconnect()
    return out, summary


@pytest.mark.ray
def test_library_builds_and_reads_back_in_blender(built):
    out, summary = built
    index = json.loads((out / "index.json").read_text())
    failed = {f["item"]: f["error"] for f in summary["failures"]}
    assert set(failed) == {"broken", "raises"}, failed
    assert failed["raises"].startswith("runtime:") and "BrokenOnPurpose" in failed["raises"]
    names = {a["name"]: a for a in index["assets"]}
    assert {"Old Red Brick", "Slate", "Red Brick Running Bond",
            "Red Bricks Blender33"} <= set(names)
    assert set(names) - {"Old Red Brick", "Slate", "Red Brick Running Bond",
                         "Red Bricks Blender33"} <= {"Red Brick Running Bond v01",
                                                     "Red Bricks Blender33 v01"}
    assert summary["assets"] == len(index["assets"]) >= 5  # at least one variant valid
    brick, slate = names["Old Red Brick"], names["Slate"]
    assert brick["catalog"] == "bricks" and brick["catalog_id"] == USER_BRICKS  # user's kept
    assert slate["catalog"] == "stone/wall" and slate["catalog_id"] == catalog_uuid("stone/wall")
    assert brick["file"] == "bricks/Old_Red_Brick.blend"
    assert names["Red Brick Running Bond"]["catalog"] == "Unsorted"
    assert {"bricks", "matfarm", "library", "test lib"} <= set(brick["tags"])
    assert brick["source"] == f"in/bricks/{ODD_IMAGE}" and brick["metric"] == "appearance"
    assert brick["loss"] is not None and f"loss {brick['loss']:.4g}" in brick["description"]
    for word in ("library sampler", "seed 5", "MCMC improvement", "matfarm 0."):
        assert word in brick["description"], word
    assert (out / ".matfarm/runs/bricks/old_red_brick/result.json").exists()
    for a in index["assets"]:
        assert (out / a["file"]).is_file() and (out / a["preview"]).is_file(), a["id"]
        with Image.open(out / a["preview"]) as img:
            assert img.size == (256, 256)
    _check_cats(out, index)
    _check_blender_view(out, index)
    _check_contact_sheet(out, index)


def _check_cats(out, index):
    text = (out / CATS_FILE).read_text()
    assert [line for line in text.splitlines() if line and not line.startswith("#")][0] \
        == "VERSION 1"
    cats = {p: u for u, p, _ in read_cats(out / CATS_FILE)}
    assert cats["Mine/Stuff"] == "11111111-2222-4333-8444-555555555555"  # user's kept
    for a in index["assets"]:
        parts = a["catalog"].split("/")
        for i in range(1, len(parts) + 1):
            assert "/".join(parts[:i]) in cats, a["catalog"]  # parents too
        assert cats[a["catalog"]] == a["catalog_id"]
    assert f"{cats['stone/wall']}:stone/wall:stone-wall" in text
    assert {c["path"] for c in index["catalogs"]} == {"bricks", "stone", "stone/wall",
                                                      "Unsorted"}


def _check_blender_view(out, index):
    """Every .blend, opened by Blender, holds its material as an asset with our metadata."""
    found = read_library(out)
    assert not found["errors"]
    by_file = {}
    for m in found["assets"]:
        by_file.setdefault(m["file"], []).append(m)
    assert set(by_file) == {a["file"] for a in index["assets"]}  # index agrees with the files
    for a in index["assets"]:
        (m,) = by_file[a["file"]]
        assert m["name"] == a["name"] and m["description"] == a["description"]
        assert m["tags"] == a["tags"] and m["catalog_id"] == a["catalog_id"]
        assert m["catalog"] == a["catalog"]  # resolved through the cats file
        assert (m["author"], m["license"], m["copyright"]) == ("Ada", "CC-BY-4.0",
                                                               "(c) 2025 Ada")
        preview = m["preview"]
        assert preview["size"] == [256, 256] and preview["custom"], a["name"]
        assert preview["std"] > 0.02 and 0.02 < preview["mean"] < 0.98, (a["name"], preview)


def _check_contact_sheet(out, index):
    page = (out / "contact.html").read_text()
    assert "<red>" not in page and "&lt;red&gt;" in page  # the source path, escaped
    images = re.findall(r'<img src="([^"]+)"', page)
    links = re.findall(r'<a href="([^"]+)"', page)
    assert len(images) == len(links) == len(index["assets"])
    for ref in images + links:
        assert not ref.startswith("/") and (out / ref).is_file(), ref
    for a in index["assets"]:
        assert a["name"] in page


@pytest.mark.ray
def test_interrupted_build_resumes_to_the_same_library(built, inputs, cache, tmp_path):
    reference, _ = built
    out = _new_library(tmp_path / "library")
    farm = _local_farm(cache)
    first: list[str] = []

    async def interrupted():
        task = None

        def progress(event):
            if getattr(event, "state", None) == "done" and not first:
                first.append(event.item)
                task.cancel()

        task = asyncio.ensure_future(build_library(_paths(inputs), SPEC, farm, out, progress))
        with pytest.raises(asyncio.CancelledError):
            await task

    try:
        asyncio.run(interrupted())
    finally:
        farm.pool.close()
    ledger = (out / ".matfarm/state.jsonl").read_text().splitlines()
    done_before = {json.loads(line)["item"] for line in ledger
                   if json.loads(line)["state"] == "done"}
    assert first and done_before and not (out / "index.json").exists()
    done_files = [out / a["file"] for line in ledger for a in json.loads(line).get("assets", ())]
    kept = {p: p.stat().st_mtime_ns for p in done_files}
    assert kept
    farm = _local_farm(cache)
    try:
        summary = asyncio.run(build_library(_paths(inputs), SPEC, farm, out))
    finally:
        farm.pool.close()
    assert summary["resumed"] >= len(done_before)
    items = [json.loads(line)["item"] for line in
             (out / ".matfarm/state.jsonl").read_text().splitlines()]
    for item in done_before:
        assert items.count(item) == 1, item  # not redone
    for path, mtime in kept.items():
        assert path.stat().st_mtime_ns == mtime, path
    mine, theirs = (json.loads((d / "index.json").read_text()) for d in (out, reference))
    assert mine == theirs
    assert (out / CATS_FILE).read_text() == (reference / CATS_FILE).read_text()
    assert (out / "contact.html").read_text() == (reference / "contact.html").read_text()
    files = sorted(p.relative_to(out) for p in out.rglob("*") if ".matfarm" not in p.parts)
    assert files == sorted(p.relative_to(reference) for p in reference.rglob("*")
                           if ".matfarm" not in p.parts)


def test_cli_builds_and_lists_a_library(inputs, cache, tmp_path):
    out = tmp_path / "cli library"
    env = dict(os.environ, MATFARM_CACHE_DIR=str(cache))
    cmd = [sys.executable, "-m", "matfarm.cli", "library", "build",
           str(inputs / "cli"), str(inputs / "progs/red_brick_running_bond.py"),
           str(inputs / "progs/bad"), "--out", str(out), "--local", "--workers", "1",
           "--n", "3", "--k", "1", "--mcmc-iters", "2", "--preset", "draft",
           "--catalogs", "tags", "--tag", "cli"]
    proc = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    assert proc.returncode == 1, proc.stderr  # raises.py failed, the rest built
    assert "raises failed" in proc.stderr and "failed  raises" in proc.stdout
    assert re.search(r"library: 2 assets in 2 catalogs from 3 inputs", proc.stdout), \
        proc.stdout
    index = json.loads((out / "index.json").read_text())
    by_name = {a["name"]: a for a in index["assets"]}
    assert by_name["Cleft Slate"]["catalog"] == "stone"  # first tag: the first folder
    assert by_name["Red Brick Running Bond"]["catalog"] == "cli"  # no folder: --tag
    listed = subprocess.run([sys.executable, "-m", "matfarm.cli", "library", "list",
                             str(out), "--json"], capture_output=True, text=True, timeout=300)
    assert listed.returncode == 0, listed.stderr
    doc = json.loads(listed.stdout)
    assert sorted(a["name"] for a in doc["assets"]) == sorted(by_name)
    assert all(a["preview_status"] == "ok" and a["catalog"] == by_name[a["name"]]["catalog"]
               for a in doc["assets"])
    again = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    assert again.returncode == 1 and "3 from before" in again.stdout
    bad = subprocess.run([*cmd[:-2], "--tag", " "], capture_output=True, text=True, env=env)
    assert bad.returncode == 2 and bad.stderr.startswith("matfarm library: ")


def test_names_catalog_ids_and_the_cats_file(tmp_path):
    from matfarm.jobs.asset_library import file_stem, plan, readable, variant_name, write_cats
    from matfarm.jobs.batch import Item, Ledger

    assert readable("red_brick") == "Red Brick" and readable("oak-floor_2") == "Oak Floor 2"
    assert file_stem(variant_name("Red Brick", 1)) == "Red_Brick_v01"
    items = [Item("walls/red_brick", tmp_path / "walls/red_brick.jpg", ("walls",)),
             Item("walls/red-brick", tmp_path / "walls/red-brick.png", ("walls",)),
             Item("red_brick", tmp_path / "red_brick.py")]
    spec = LibrarySpec(variants=2, catalogs="folders")
    planned = plan(items, spec, [tmp_path], Ledger(tmp_path / "meta"),
                   [(USER_BRICKS, "walls", "walls")])
    assert [(p.name, p.catalog, p.kind) for p in planned] == [
        ("Red Brick", "walls", "image"), ("Red Brick 2", "walls", "image"),
        ("Red Brick", "Unsorted", "program")]
    assert planned[0].catalog_id == USER_BRICKS and planned[2].catalog_id == \
        catalog_uuid("Unsorted")
    by_tag = plan(items, LibrarySpec(catalogs="tags", tags=["x"]), [tmp_path],
                  Ledger(tmp_path / "meta"), [])
    assert [p.catalog for p in by_tag] == ["walls", "walls", "x"]
    cats = tmp_path / CATS_FILE
    cats.write_text(USER_CATS)
    ids = write_cats(cats, read_cats(cats), ["stone/wall", "bricks"])
    assert ids["bricks"] == USER_BRICKS and ids["stone"] == catalog_uuid("stone")
    text = cats.read_text()
    assert text.startswith("# This is an Asset Catalog Definition file for Blender.")
    assert [ln for ln in text.splitlines() if ln and ln[0] != "#"][0] == "VERSION 1"
    assert (tmp_path / (CATS_FILE + "~")).read_text() == USER_CATS  # Blender-style backup
    assert write_cats(cats, read_cats(cats), ["stone/wall"]) == ids and cats.read_text() == text
    with pytest.raises(Exception, match="variants"):
        LibrarySpec(variants=-1).check()

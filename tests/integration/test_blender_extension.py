# SPDX-License-Identifier: GPL-3.0-or-later
"""The Blender extension (``blender_extension/``), built with Blender's own tool and used in
bpy 5.0.1 against a real ``matfarm serve`` (tests/blender_ext/driver.py does the clicking)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SOURCE = REPO / "blender_extension"
PHOTO = REPO / "examples" / "images" / "brick_variant.jpg"
NOT_AN_IMAGE = REPO / "README.md"
SMALL = {"n": 3, "k": 2, "mcmc_iters": 0, "preset": "draft"}
"""A small job: two valid candidates (the best and one alternative), no MCMC."""


def blender_ext_tool() -> Path | None:
    """Blender's extension command line (``blender --command extension``), as bpy ships it."""
    import importlib.util

    spec = importlib.util.find_spec("bpy")
    if spec is None or not spec.submodule_search_locations:
        return None
    root = Path(next(iter(spec.submodule_search_locations)))
    found = sorted(root.glob("*/scripts/addons_core/bl_pkg/cli/blender_ext.py"))
    return found[-1] if found else None


TOOL = blender_ext_tool()
pytestmark = [pytest.mark.blender,
              pytest.mark.skipif(TOOL is None, reason="bpy (with its extension tool) is not "
                                 "installed")]


@pytest.fixture(scope="module")
def ext_zip(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("ext")
    proc = subprocess.run([sys.executable, str(TOOL), "build", "--source-dir", str(SOURCE),
                           "--output-dir", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    (zip_path,) = out.glob("matfarm-*.zip")
    return zip_path


def test_the_package_builds_and_validates(ext_zip):
    names = set(zipfile.ZipFile(ext_zip).namelist())
    assert {"blender_manifest.toml", "__init__.py", "client.py", "session.py", "importer.py",
            "ui.py"} <= names
    assert not any("__pycache__" in n or n.endswith(".pyc") for n in names), names
    proc = subprocess.run([sys.executable, str(TOOL), "validate", str(ext_zip)],
                          capture_output=True, text=True)
    assert proc.returncode == 0 and "Success" in proc.stdout, proc.stdout + proc.stderr


def _library_folders(root: Path, blend: Path) -> tuple[Path, Path]:
    """A folder laid out as ``matfarm library build`` writes one, and one that is not."""
    good = root / "lib"
    (good / "walls").mkdir(parents=True)
    (good / "blender_assets.cats.txt").write_text("VERSION 1\n\n", encoding="utf-8")
    (good / "walls" / "brick.blend").write_bytes(blend.read_bytes())
    bad = root / "empty"
    bad.mkdir()
    return good, bad


def _drive(tmp: Path, scenario: dict) -> list[dict]:
    path = tmp / "scenario.json"
    path.write_text(json.dumps(scenario), encoding="utf-8")
    (tmp / "blender-user").mkdir()
    env = {**os.environ, "BLENDER_USER_RESOURCES": str(tmp / "blender-user")}
    proc = subprocess.run([sys.executable, "-m", "tests.blender_ext.driver", str(path)],
                          capture_output=True, text=True, env=env, cwd=REPO, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "Traceback" not in proc.stdout + proc.stderr, proc.stdout[-3000:] + proc.stderr
    line = next(x for x in proc.stdout.splitlines() if x.startswith("RESULT "))
    return json.loads(line[len("RESULT "):])


def test_a_photo_becomes_a_material_in_blender(service, ext_zip, tmp_path):
    token = service.token(role="user", name="blender-artist")
    saved = tmp_path / "scene.blend"
    first = tmp_path / "first"
    first.mkdir()
    steps = [
        {**SMALL, "top": 1, "mark_asset": True, "assign": True},
        {**SMALL, "n": 2, "k": 1, "source": "IMAGE", "pack": True, "top": 0,
         "mark_asset": False, "assign": False},
        {**SMALL, "token": "mf_not_a_token"},
        {**SMALL, "server": "http://127.0.0.1:9"},
        {"n": 40, "k": 20, "mcmc_iters": 200, "preset": "draft", "cancel": True},
        {**SMALL, "photo": str(NOT_AN_IMAGE)},
    ]
    results = _drive(first, {"zip": str(ext_zip), "server": service.url, "token": token,
                             "photo": str(PHOTO), "steps": steps, "save": str(saved)})
    made, packed, bad_token, unreachable, cancelled, not_image = results

    # 1: the best material and one alternative, assigned, marked as assets with previews
    assert made["submitted"] == ["FINISHED"]
    level, message = made["reports"][-1]
    assert level == "INFO" and "imported 'matfarm brick_variant'" in message, made["reports"]
    best, alt = made["imported"]
    assert made["new_materials"] == sorted([best["name"], alt["name"]])
    assert (best["name"], alt["name"]) == ("matfarm brick_variant",
                                           "matfarm brick_variant alt 1")
    assert made["cube_material"] == best["name"]
    job = service.job(token, best["matfarm"]["job"])
    assert job["state"] == "done" and job["owner"] == "blender-artist"
    assert best["matfarm"]["server"] == service.url
    assert best["matfarm"]["origin"] == job["summary"]["origin"]
    assert best["matfarm"]["loss"] == pytest.approx(job["summary"]["best_loss"])
    assert best["matfarm"]["metric"] == job["summary"]["metric"] == "appearance"
    assert {"ShaderNodeOutputMaterial", "ShaderNodeBsdfPrincipled"} <= set(best["nodes"])
    assert alt["matfarm"]["job"] == job["id"] and "candidate" in alt["matfarm"]
    assert alt["matfarm"]["loss"] >= best["matfarm"]["loss"]
    assert f"candidates/cand_{alt['matfarm']['candidate']:03d}.blend" in job["artifacts"]
    for mat in (best, alt):
        assert mat["asset"] and "matfarm" in mat["tags"]
        assert mat["preview_size"] == [512, 512] and mat["preview_mean"] > 0.05, mat

    # 2: an image datablock packed into the file; no alternatives, no asset, not assigned
    assert [m["name"] for m in packed["imported"]] == ["matfarm brick_variant.001"]
    assert not packed["imported"][0]["asset"]
    assert packed["cube_material"] == best["name"]

    # 3-5: reports, nothing imported
    assert bad_token["reports"] == [["ERROR", "the server refused the token (401): set a "
                                     "valid token in the matfarm preferences"]]
    assert unreachable["reports"][0][0] == "ERROR"
    assert "cannot reach the matfarm server at http://127.0.0.1:9" in \
        unreachable["reports"][0][1]
    level, message = cancelled["reports"][0]
    assert level == "WARNING" and "was cancelled; nothing imported" in message
    job_id = message.split()[2]
    assert service.job(token, job_id)["state"] == "cancelled"
    level, message = not_image["reports"][0]
    assert level == "ERROR" and message.startswith("the server answered 400"), message
    for r in (bad_token, unreachable, cancelled, not_image):
        assert r["new_materials"] == [] and r["imported"] == []

    # the token is in the preferences only: never in the saved file
    data = saved.read_bytes()
    assert data.startswith(b"BLENDER") and token.encode() not in data
    assert b"blender-artist" not in data  # nor the owner

    # an asset library folder, registered once; a folder that is not one is refused
    good, bad = _library_folders(tmp_path, saved)
    second = tmp_path / "second"
    second.mkdir()
    libs = _drive(second, {"zip": str(ext_zip), "server": service.url, "token": token,
                           "photo": str(PHOTO), "steps": [
                               {"library": str(good)}, {"library": str(good)},
                               {"library": str(bad)}, {"broken_import": job["id"]}]})
    assert libs[0]["result"] == libs[1]["result"] == ["FINISHED"]
    assert [lib for lib in libs[1]["libraries"] if lib[0] == "mf test"] == \
        [["mf test", str(good.resolve())]]
    assert "is not an asset library" in libs[2]["result"][0]
    assert libs[2]["libraries"] == libs[1]["libraries"]
    # an import that fails part-way leaves nothing behind
    broken = libs[3]
    assert broken["error"] and "bad.blend" in broken["error"], broken
    assert broken["after"] == broken["before"], broken

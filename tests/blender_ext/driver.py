# SPDX-License-Identifier: GPL-3.0-or-later
"""Drive the matfarm Blender extension inside bpy, as a person in Blender would.

Run by ``tests/integration/test_blender_extension.py`` in a Python that has ``bpy``, with
``BLENDER_USER_RESOURCES`` pointing at a fresh folder::

    python -m tests.blender_ext.driver SCENARIO.json

The scenario names the extension's zip, the server, the token, the photo and the steps; the
driver installs the zip with Blender's own installer, sets the preferences, presses the
panel's buttons (calls the operators), runs the extension's timer function the way
Blender's event loop would until it stops, and prints one JSON line with what it saw.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import bpy

MODULE = "bl_ext.user_default.matfarm"


def install(zip_path: str) -> object:
    result = bpy.ops.extensions.package_install_files(
        filepath=zip_path, repo="user_default", enable_on_install=True)
    if result != {"FINISHED"}:
        raise SystemExit(f"install failed: {result}")
    return sys.modules[MODULE]


def run_timer(ext: object, timeout: float, cancel_when_running: bool = False) -> float:
    """Call the registered timer function until it ends, as the event loop would."""
    tick = ext.ui.tick
    assert bpy.app.timers.is_registered(tick), "submit did not register the timer"
    t0 = time.monotonic()
    cancelled = False
    while True:
        t = time.monotonic()
        interval = tick()
        assert time.monotonic() - t < 0.5, "the timer blocked the main thread"
        if interval is None:
            break
        if cancel_when_running and not cancelled and ext.ui.State.session.status.job_id \
                and ext.ui.State.session.status.phase == "running":
            assert bpy.ops.matfarm.cancel() == {"FINISHED"}
            cancelled = True
        if time.monotonic() - t0 > timeout:
            raise SystemExit("the job did not finish in time")
        time.sleep(interval)
    bpy.app.timers.unregister(tick)  # what Blender does when a timer returns None
    assert tick() is None, "the timer does more after it has ended"
    return time.monotonic() - t0


def material_info(mat: bpy.types.Material) -> dict:
    preview = mat.preview
    pixels = list(preview.image_pixels_float) if preview is not None else []
    return {"name": mat.name, "nodes": sorted(n.bl_idname for n in mat.node_tree.nodes),
            "matfarm": mat["matfarm"].to_dict() if "matfarm" in mat else None,
            "asset": mat.asset_data is not None,
            "tags": [t.name for t in mat.asset_data.tags] if mat.asset_data else [],
            "preview_size": list(preview.image_size) if preview is not None else None,
            "preview_mean": sum(pixels) / len(pixels) if pixels else 0.0}


def job_step(ext: object, step: dict, photo: str) -> dict:
    scene = bpy.context.scene
    s = scene.matfarm
    if step.get("source") == "IMAGE":
        s.source = "IMAGE"
        s.image = bpy.data.images.load(photo)
        if step.get("pack"):
            s.image.pack()
    else:
        s.source, s.filepath = "FILE", photo
    for key in ("n", "k", "mcmc_iters", "preset", "top", "mark_asset", "assign", "metric"):
        if key in step:
            setattr(s, key, step[key])
    before = {m.name for m in bpy.data.materials}
    submitted = bpy.ops.matfarm.submit()
    out = {"submitted": sorted(submitted)}
    if submitted == {"FINISHED"}:
        out["seconds"] = run_timer(ext, step.get("timeout", 600), step.get("cancel", False))
    out["reports"] = [list(r) for r in ext.ui.State.reports]
    out["new_materials"] = sorted({m.name for m in bpy.data.materials} - before)
    out["imported"] = [material_info(bpy.data.materials[n]) for n in ext.ui.State.imported
                       if n in bpy.data.materials]
    cube = bpy.data.objects.get("Cube")
    out["cube_material"] = cube.active_material.name if cube and cube.active_material else None
    ext.ui.State.reports.clear()
    ext.ui.State.imported = []
    return out


def broken_import(ext: object, job_id: str, tmp: Path) -> dict:
    """Import a job whose alternative's file is damaged: all or nothing."""
    prefs = bpy.context.preferences.addons[MODULE].preferences
    client = ext.client.Client(prefs.server_url, prefs.token)
    job = client.job(job_id)
    files = {"best.blend": tmp / "best.blend", "candidates/cand_001.blend": tmp / "bad.blend"}
    files["best.blend"].write_bytes(client.artifact(job_id, "best.blend"))
    files["candidates/cand_001.blend"].write_bytes(b"BLENDER-v500 but not really")
    before = {c: len(getattr(bpy.data, c)) for c in ("materials", "node_groups", "images")}
    try:
        ext.importer.import_job(files, job, prefs.server_url,
                                ext.importer.ImportOptions(name="broken"))
        error = None
    except (OSError, RuntimeError, ValueError) as err:
        error = str(err)
    after = {c: len(getattr(bpy.data, c)) for c in before}
    return {"error": error, "before": before, "after": after}


def main() -> None:
    scenario = json.loads(Path(sys.argv[1]).read_text())
    ext = install(scenario["zip"])
    prefs = bpy.context.preferences.addons[MODULE].preferences
    results = []
    for step in scenario["steps"]:
        prefs.server_url = step.get("server", scenario["server"])
        prefs.token = step.get("token", scenario["token"])
        if "broken_import" in step:
            results.append(broken_import(ext, step["broken_import"], Path(sys.argv[1]).parent))
            continue
        if "library" in step:
            try:
                res = sorted(bpy.ops.matfarm.register_library(directory=step["library"],
                                                              name="mf test"))
            except RuntimeError as err:  # an operator's ERROR report, raised to a script
                res = [str(err)]
            libs = [(lib.name, lib.path) for lib in
                    bpy.context.preferences.filepaths.asset_libraries]
            results.append({"result": res, "libraries": libs})
            continue
        results.append(job_step(ext, step, step.get("photo", scenario["photo"])))
    if scenario.get("save"):
        bpy.ops.wm.save_as_mainfile(filepath=scenario["save"], compress=False)
    print("RESULT " + json.dumps(results))  # noqa: T201


if __name__ == "__main__":
    main()

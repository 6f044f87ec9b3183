# SPDX-License-Identifier: GPL-3.0-or-later
"""Bring a finished job's materials into the open file (main thread only).

Each material is appended from its ``.blend``; everything the append brought in (the material,
its node groups, images) is removed again if any step fails, so nothing is half-imported.
Provenance goes into the material's ``matfarm`` custom property (server, job, origin, loss,
metric; never the token).
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

import bpy

_COLLECTIONS = ("materials", "node_groups", "images", "textures")
_CANDIDATE = re.compile(r"^candidates/cand_(\d+)\.blend$")


@dataclass(frozen=True)
class ImportOptions:
    name: str
    """Base name of the imported materials."""
    assign: bool = False
    """Put the best material on the active object."""
    mark_asset: bool = False
    """Mark each imported material as an asset, its render as the preview."""


def _ids() -> dict[str, set]:
    return {c: set(getattr(bpy.data, c)) for c in _COLLECTIONS}


def _remove_new(before: dict[str, set]) -> None:
    for c in _COLLECTIONS:
        coll = getattr(bpy.data, c)
        for item in set(coll) - before[c]:
            coll.remove(item)


def _append(path: Path) -> bpy.types.Material:
    with bpy.data.libraries.load(str(path), link=False) as (src, dst):
        if len(src.materials) != 1:
            raise ValueError(f"{path.name} holds {len(src.materials)} materials, not one")
        dst.materials = list(src.materials)
    material = dst.materials[0]
    if material is None or material.node_tree is None:
        raise ValueError(f"{path.name} did not give a node material")
    return material


def set_preview(idblock: bpy.types.ID, jpeg: Path) -> None:
    """``idblock``'s preview from an image file."""
    image = bpy.data.images.load(str(jpeg), check_existing=False)
    try:
        width, height = image.size
        pixels = [0.0] * (width * height * 4)
        image.pixels.foreach_get(pixels)
        preview = idblock.preview_ensure()
        preview.image_size = (width, height)
        preview.image_pixels_float.foreach_set(pixels)
    finally:
        bpy.data.images.remove(image)


def _provenance(job: dict, server: str, origin: str, loss: object, candidate: int | None
                ) -> dict:
    summary = job.get("summary") or {}
    out = {"server": server, "job": str(job.get("id", "")), "origin": origin,
           "metric": str(summary.get("metric", ""))}
    if isinstance(loss, int | float):
        out["loss"] = float(loss)
    if candidate is not None:
        out["candidate"] = candidate
    return {k: v for k, v in out.items() if v != ""}


def _candidate_losses(files: dict[str, Path]) -> dict[int, tuple[str, float | None]]:
    result = files.get("result.json")
    if result is None:
        return {}
    try:
        data = json.loads(result.read_text(encoding="utf-8"))
        return {int(c["index"]): (str(c.get("origin", "")), c.get("loss"))
                for c in data.get("candidates", [])}
    except (ValueError, KeyError, TypeError):
        return {}


def _finish(material: bpy.types.Material, name: str, info: dict, jpeg: Path | None,
            mark_asset: bool) -> None:
    material.name = name
    material["matfarm"] = info
    if mark_asset:
        material.asset_mark()
        material.asset_data.description = \
            f"matfarm job {info.get('job', '')}: {info.get('origin', '')}"
        if "matfarm" not in material.asset_data.tags:
            material.asset_data.tags.new("matfarm")
        if jpeg is not None:
            set_preview(material, jpeg)
    elif material.asset_data is not None:
        material.asset_clear()


def import_job(files: dict[str, Path], job: dict, server: str, options: ImportOptions,
               obj: bpy.types.Object | None = None) -> list[bpy.types.Material]:
    """The job's best material, then its exported candidates (best first); all or none."""
    before = _ids()
    try:
        summary = job.get("summary") or {}
        best = _append(files["best.blend"])
        _finish(best, options.name, _provenance(job, server, str(summary.get("origin", "")),
                                                summary.get("best_loss"), None),
                files.get("best.jpg"), options.mark_asset)
        made = [best]
        losses = _candidate_losses(files)
        blends = {int(m[1]): n for n in files if (m := _CANDIDATE.match(n))}
        order = sorted(blends, key=lambda i: (losses.get(i, ("", None))[1] or float("inf"), i))
        for rank, index in enumerate(order, start=1):
            name = blends[index]
            origin, loss = losses.get(index, ("", None))
            mat = _append(files[name])
            _finish(mat, f"{options.name} alt {rank}",
                    _provenance(job, server, origin, loss, index),
                    files.get(name[:-len(".blend")] + ".jpg"), options.mark_asset)
            made.append(mat)
        if options.assign and obj is not None:
            assign(obj, best)
        return made
    except Exception:
        _remove_new(before)
        raise


def assign(obj: bpy.types.Object, material: bpy.types.Material) -> None:
    """``material`` in the active slot of ``obj`` (a new slot when it has none)."""
    data = getattr(obj, "data", None)
    if data is None or not hasattr(data, "materials"):
        raise ValueError(f"the active object {obj.name!r} cannot hold materials")
    if obj.material_slots:
        obj.active_material = material
    else:
        data.materials.append(material)

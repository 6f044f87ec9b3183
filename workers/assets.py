# SPDX-License-Identifier: GPL-3.0-or-later
"""Read Blender asset files back: the materials marked as assets, their metadata and previews.

    python -m matfarm.workers.assets --out RESULT.json FILE.blend...

runs in a Blender child process (bpy is never imported by the caller): every file is linked
with ``bpy.data.libraries.load(path, link=True, assets_only=True)``, which reads datablocks and
their asset metadata without opening the file as the current one and without running any
script it holds. :func:`read_assets` starts that child and returns what it found. Blender's own
chatter goes to the child's stdout; the result travels in a file.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from matfarm.errors import WorkerError

READ_TIMEOUT_S = 300.0


def read_assets(paths: list[Path], python: str = sys.executable,
                timeout_s: float = READ_TIMEOUT_S) -> dict[str, dict[str, Any]]:
    """For each ``.blend`` path (as a string key): ``{"materials": [...]}`` with every material
    marked as an asset (see :func:`_material`), or ``{"error": text}`` for an unreadable file.

    Raises:
        WorkerError: The Blender child failed or timed out.
    """
    if not paths:
        return {}
    with tempfile.TemporaryDirectory(prefix="matfarm-assets-") as tmp:
        out = Path(tmp) / "assets.json"
        cmd = [python, "-m", "matfarm.workers.assets", "--out", str(out),
               *(str(p) for p in paths)]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s,
                                  cwd=tmp, check=False)
        except subprocess.TimeoutExpired as err:
            raise WorkerError(f"reading {len(paths)} asset files took over {timeout_s:.0f} s"
                              ) from err
        if proc.returncode != 0 or not out.exists():
            tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
            raise WorkerError(f"the asset reader exited with {proc.returncode}: "
                              + " | ".join(tail))
        return json.loads(out.read_text(encoding="utf-8"))


def _preview(material: Any) -> dict[str, Any]:
    """Size of ``material``'s preview and the mean / standard deviation of its RGB pixels
    (a blank preview has std 0)."""
    import numpy as np

    preview = material.preview
    if preview is None:
        return {"size": [0, 0], "mean": 0.0, "std": 0.0, "custom": False}
    width, height = preview.image_size
    stats = {"size": [int(width), int(height)], "mean": 0.0, "std": 0.0,
             "custom": bool(preview.is_image_custom)}
    if width and height:
        pixels = np.empty(width * height * 4, dtype=np.float32)
        preview.image_pixels_float.foreach_get(pixels)
        rgb = pixels.reshape(-1, 4)[:, :3]
        stats.update(mean=float(rgb.mean()), std=float(rgb.std()))
    return stats


def _material(material: Any) -> dict[str, Any]:
    """One asset material's name, metadata and preview."""
    data = material.asset_data
    return {"name": material.name, "description": data.description,
            "tags": [t.name for t in data.tags], "catalog_id": data.catalog_id,
            "author": data.author, "license": data.license, "copyright": data.copyright,
            "preview": _preview(material)}


def inspect(bpy: Any, path: Path) -> dict[str, Any]:
    """The asset materials of one ``.blend`` file (linked, never opened or run)."""
    try:
        with bpy.data.libraries.load(str(path), link=True, assets_only=True) as (src, dst):
            dst.materials = list(src.materials)
    except (OSError, RuntimeError) as err:
        return {"error": str(err)}
    found = [_material(m) for m in dst.materials if m is not None and m.asset_data is not None]
    return {"materials": sorted(found, key=lambda m: m["name"])}


def main(argv: list[str] | None = None) -> int:
    """Inspect every file given and write the JSON result."""
    parser = argparse.ArgumentParser(prog="matfarm.workers.assets")
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("files", nargs="+", type=Path)
    args = parser.parse_args(argv)
    import bpy

    result = {str(p): inspect(bpy, p) for p in args.files}
    args.out.write_text(json.dumps(result, indent=1, sort_keys=True), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())

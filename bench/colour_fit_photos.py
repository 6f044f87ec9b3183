# SPDX-License-Identifier: GPL-3.0-or-later
"""The library sampler with and without colour fitting, side by side on real photos.

For each photo the same job runs twice in one process on the same render pool and cache:
``colour_fit=False`` (the sampler as it was: library materials in their own colours) and
``colour_fit=True`` (the default). Each run reports the selected candidate's loss under the
job's metric, the final loss (after MCMC, when ``--iters`` > 0), the **mean CIELAB distance**
between the photo and the result (``jobs.colour_fit.lab_distance``: Delta E of the mean Lab
colours outside the highlight disk), the chosen material and the wall time. A contact
sheet (photo | without | with) goes to ``--sheet``.

    .venv/bin/python bench/colour_fit_photos.py ../shared/photos/*.png \\
        [--n 20] [--k 8] [--iters 0] [--sheet docs/colour-fit-sheet.jpg] [--out FILE.jsonl]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from PIL import Image, ImageDraw

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.farm import FarmPlan, build_farm  # noqa: E402
from matfarm.jobs.colour_fit import colour_stats, lab_distance  # noqa: E402
from matfarm.jobs.farm import Farm  # noqa: E402
from matfarm.jobs.models import JobSpec  # noqa: E402
from matfarm.jobs.run import run_job  # noqa: E402
from matfarm.settings import load_settings  # noqa: E402
from matfarm.workers.settings import RenderSettings  # noqa: E402

TILE = 192


def _run(photo: Path, spec: JobSpec, farm: Farm, out: Path) -> dict:
    t0 = time.monotonic()
    result = asyncio.run(run_job(photo, spec, farm, out))
    wall = time.monotonic() - t0
    row = {"colour_fit": spec.colour_fit, "metric": result.metric, "n": result.n,
           "k": result.k, "wall_s": round(wall, 1)}
    if result.best is None:
        return row
    chosen = result.candidates[result.selected]
    row.update(selected_loss=result.best.selected_loss, final_loss=result.best.loss,
               origin=chosen.origin,
               lab_distance=lab_distance(colour_stats((out / "best.jpg").read_bytes()),
                                         colour_stats((out / "input.jpg").read_bytes())),
               colour_fit_s=round(result.timings.get("colour_fit", 0.0), 1))
    return row


def _tile(path: Path, caption: str) -> Image.Image:
    with Image.open(path) as im:
        tile = im.convert("RGB").resize((TILE, TILE), Image.Resampling.LANCZOS)
    draw = ImageDraw.Draw(tile)
    draw.rectangle((0, TILE - 14, TILE, TILE), fill=(0, 0, 0))
    draw.text((3, TILE - 13), caption[:34], fill=(255, 255, 255))
    return tile


def _photo_rows(photo: Path, args: argparse.Namespace, farm: Any) -> tuple[list, list]:
    """One photo without and with colour fitting: the two JSON rows and the sheet's tiles
    (the input, then each run's best render)."""
    rows, tiles = [], []
    for fit in (False, True):
        spec = JobSpec(n=args.n, k=args.k, mcmc_iters=args.iters, colour_fit=fit)
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp)
            row = {"photo": photo.name, **_run(photo, spec, farm, out)}
            if not tiles:
                tiles.append(_tile(out / "input.jpg", photo.stem.split("__")[-1]))
            if (out / "best.jpg").exists():
                tiles.append(_tile(out / "best.jpg", f"{row['origin'].split(':')[1]}"
                                                     f" dE {row['lab_distance']:.1f}"))
        print(json.dumps(row), flush=True)
        rows.append(row)
    return rows, tiles


def _print_means(rows: list[dict]) -> None:
    for fit in (False, True):
        mine = [r for r in rows if r["colour_fit"] == fit and "lab_distance" in r]
        if mine:
            print(json.dumps({"colour_fit": fit, "photos": len(mine),
                              **{f"mean_{key}": statistics.mean(r[key] for r in mine)
                                 for key in ("lab_distance", "selected_loss", "final_loss")}}))


def _save_sheet(path: Path, sheet_rows: list[list[Image.Image]]) -> None:
    sheet = Image.new("RGB", (3 * TILE, TILE * len(sheet_rows)), (40, 40, 40))
    for y, tiles in enumerate(sheet_rows):
        for x, tile in enumerate(tiles):
            sheet.paste(tile, (x * TILE, y * TILE))
    sheet.save(path, quality=88)


def main() -> None:
    """Run every photo both ways; print one JSON row per run and the means."""
    ap = argparse.ArgumentParser()
    ap.add_argument("photos", nargs="+", type=Path)
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--k", type=int, default=8)
    ap.add_argument("--iters", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--sheet", type=Path, default=None)
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    settings = RenderSettings(threads=1)
    farm, _ = build_farm(load_settings(), FarmPlan(workers=args.workers, local=True,
                                                   render=settings))
    rows, sheet_rows = [], []
    try:
        for photo in args.photos:
            photo_rows, tiles = _photo_rows(photo, args, farm)
            rows += photo_rows
            sheet_rows.append(tiles)
    finally:
        farm.pool.close()
    _print_means(rows)
    if args.out:
        with args.out.open("a") as f:
            for r in rows:
                f.write(json.dumps(r) + "\n")
    if args.sheet and sheet_rows:
        _save_sheet(args.sheet, sheet_rows)


if __name__ == "__main__":
    main()

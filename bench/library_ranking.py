# SPDX-License-Identifier: GPL-3.0-or-later
"""Time of ranking the shipped library against one photo: described afresh, or with the
renders' descriptors stored (``scoring.descriptors``), side by side in one run.

    .venv/bin/python bench/library_ranking.py [--cache DIR] [--threads 1] [--photo PATH]

The library renders come from ``--cache`` (a ``MATFARM_CACHE_DIR``; rendered there first
if missing, as a job would). Prints one JSON line per way, then the ratio.
"""

from __future__ import annotations

import argparse
import asyncio
import io
import json
import sys
import tempfile
import time
from pathlib import Path

from PIL import Image

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.actors.pool import LocalRenderPool  # noqa: E402
from matfarm.actors.scorer import LocalScorer  # noqa: E402
from matfarm.jobs.library_index import RANKING_SETTINGS, library_renders  # noqa: E402
from matfarm.workers.supervisor import WorkerSettings  # noqa: E402

PHOTO = ROOT.parent / "shared" / "photos" / "deschaintre2018__IMG_20180105_114506.png"


def _renders(cache: Path) -> list[bytes]:
    pool = LocalRenderPool(2, WorkerSettings(render=RANKING_SETTINGS))
    try:
        items = asyncio.run(library_renders(pool, cache))
    finally:
        pool.close()
    return [jpeg for _, _, _, jpeg in items]


def main() -> None:
    """Rank the library three ways and print the times."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--cache", type=Path, default=Path("~/.cache/matfarm").expanduser())
    ap.add_argument("--threads", type=int, default=1, help="torch threads (a scorer actor: 1)")
    ap.add_argument("--photo", type=Path, default=PHOTO)
    args = ap.parse_args()
    import torch

    torch.set_num_threads(args.threads)
    jpegs = _renders(args.cache)
    buf = io.BytesIO()
    Image.open(args.photo).convert("RGB").save(buf, "JPEG", quality=95)
    scorer = LocalScorer("appearance", buf.getvalue())
    rows = {}
    with tempfile.TemporaryDirectory() as store:
        for way, kept in (("described", None), ("storing", store), ("stored", store)):
            t0 = time.perf_counter()
            losses = scorer.losses_now(jpegs, kept)
            seconds = time.perf_counter() - t0
            rows[way] = {"way": way, "materials": len(jpegs), "seconds": round(seconds, 3),
                         "ms_per_material": round(1000 * seconds / len(jpegs), 2),
                         "best": min(range(len(losses)), key=losses.__getitem__),
                         "threads": args.threads}
            print(json.dumps(rows[way]), flush=True)
    same = rows["described"]["best"] == rows["stored"]["best"]
    print(f"stored / described: {rows['stored']['seconds'] / rows['described']['seconds']:.4f}"
          f" (same choice: {same})")


if __name__ == "__main__":
    main()

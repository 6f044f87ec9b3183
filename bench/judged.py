# SPDX-License-Identifier: GPL-3.0-or-later
"""Agreement of each metric with the judged set (tests/data/judged): top-1, top-3, triplets.

    .venv/bin/python bench/judged.py [--renders DIR] [--metrics appearance,texture-swd,...]
                                     [--folds] [--set key=value ...]

Every library material is rendered at the ranking preset (``jobs.library_index``'s
``RANKING_SETTINGS``) unless ``--renders`` names a folder of ``<stem>.jpg`` renders; each
metric ranks them against every photo of ``../shared/photos``. ``--folds`` also reports the
two halves of the photos (even and odd positions) apart, for choosing knobs on one half and
reading the other. ``--set`` changes ``ScoringConfig`` fields (e.g.
``appearance_texture_weight=2``). Prints one JSON line per metric, then a markdown table.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.materials.library import entries  # noqa: E402
from matfarm.scoring import ScoringConfig, availability, get_metric  # noqa: E402
from matfarm.scoring.agreement import (  # noqa: E402
    JudgedSet,
    agreement,
    distance_table,
    load_judged,
)
from matfarm.scoring.images import load_image  # noqa: E402

JUDGED = ROOT / "tests" / "data" / "judged" / "photos.json"
PHOTOS = ROOT.parent / "shared" / "photos"


def render_library(out: Path, only: tuple[str, ...] = ()) -> Path:
    """Render the library materials (``only`` these stems, if given) at the ranking preset
    into ``out/<stem>.jpg``."""
    from matfarm.jobs.library_index import RANKING_SETTINGS
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.supervisor import Supervisor, WorkerSettings
    out.mkdir(parents=True, exist_ok=True)
    sup = Supervisor(WorkerSettings(render=RANKING_SETTINGS))
    try:
        for e in (e for e in entries() if not only or e.path.stem in only):
            res = sup.render(RenderRequest(request_id=e.key.replace("/", "-"), source=e.source,
                                           settings=RANKING_SETTINGS))
            (out / f"{e.path.stem}.jpg").write_bytes(res.jpeg)
    finally:
        sup.close()
    return out


def _value(text: str) -> object:
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def rows(judged: JudgedSet, metrics: list[str], renders: Path, cfg: ScoringConfig,
         folds: bool) -> list[dict]:
    """One agreement row per metric (and per fold)."""
    photos = {p.photo: load_image(PHOTOS / f"{p.photo}.png") for p in judged.photos}
    mats = {e.path.stem: load_image(renders / f"{e.path.stem}.jpg") for e in entries()
            if not judged.materials or e.path.stem in judged.materials}
    out = []
    for name in metrics:
        avail = availability(name, cfg)
        if not avail.available:
            out.append({"metric": name, "available": False, "reason": avail.reason})
            continue
        metric = get_metric(name, cfg)
        t0 = time.perf_counter()
        table = distance_table(metric, photos, mats, cfg.size)
        seconds = time.perf_counter() - t0
        parts = {"all": judged}
        if folds:
            for k, label in ((0, "even"), (1, "odd")):
                keep = {p.photo for i, p in enumerate(judged.photos) if i % 2 == k}
                parts[label] = JudgedSet(tuple(p for p in judged.photos if p.photo in keep),
                                         tuple(t for t in judged.triplets if t[0] in keep),
                                         judged.materials)
        for label, part in parts.items():
            agr = agreement(part, table, metric.name, metric.higher_is_better)
            out.append({"metric": metric.name, "photos": label, "judged": len(agr.judged),
                        "top1": round(agr.top(1), 3), "top3": round(agr.top(3), 3),
                        "triplets": f"{agr.triplets_right}/{agr.triplets_total}",
                        "triplet_accuracy": round(agr.triplet_accuracy, 3),
                        "seconds": round(seconds, 1),
                        "rankings": [[r.photo, list(r.top), r.hit_rank] for r in agr.photos]})
    return out


def main() -> None:
    """Command line."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--renders", type=Path)
    ap.add_argument("--metrics", default="appearance,texture-swd,swd-pyramid,style,clip")
    ap.add_argument("--folds", action="store_true")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    args = ap.parse_args()
    cfg = ScoringConfig(**{k: _value(v) for k, _, v in (s.partition("=") for s in args.set)})
    judged = load_judged(JUDGED)
    renders = args.renders or render_library(Path("/tmp/matfarm-judged-renders"),
                                             judged.materials)
    result = rows(judged, args.metrics.split(","), renders, cfg, args.folds)
    for row in result:
        print(json.dumps(row))  # noqa: T201
    print("\n| metric | photos | judged | top-1 | top-3 | triplets |")  # noqa: T201
    print("|---|---|---|---|---|---|")  # noqa: T201
    for r in result:
        if r.get("available", True):
            print(f"| {r['metric']} | {r['photos']} | {r['judged']} | {r['top1']:.0%} | "  # noqa: T201
                  f"{r['top3']:.0%} | {r['triplets']} ({r['triplet_accuracy']:.0%}) |")
        else:
            print(f"| {r['metric']} | not available: {r['reason']} | | | | |")  # noqa: T201


if __name__ == "__main__":
    main()

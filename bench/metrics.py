# SPDX-License-Identifier: GPL-3.0-or-later
"""Throughput of every metric at 512x512 on this machine, and the real-photo ranking check.

Prints JSON lines. Per metric: seconds to describe the target once, candidates per second at
batch sizes 1 and 4, and the implied metric cost per MCMC step (one candidate against a
cached target) next to a 1-3 s render. Metrics whose weights are absent are timed with random
weights of the same architecture (``"weights": "random"``): same cost, meaningless values.
Then the texture-swd ranking on the real photos (if present): how often a crop of photo i
scores closer to photo i than the other photos do.

    .venv/bin/python bench/metrics.py [--repeats 2] [--photos ../shared/photos] [--no-photos]
"""

from __future__ import annotations

import argparse
import json
import platform
import tempfile
import time
from pathlib import Path

import torch

from matfarm.scoring import Scorer, ScoringConfig, WeightsNotFoundError, get_metric
from matfarm.scoring.clip import ClipSimilarity
from matfarm.scoring.images import load_image, to_batch
from matfarm.scoring.style import StyleLoss
from matfarm.scoring.swd import VGGSWD, PyramidSWD
from matfarm.scoring.vgg import VGG19Features
from matfarm.settings import load_settings

RENDER_S = (1.0, 3.0)


def emit(**fields):
    print(json.dumps(fields), flush=True)


def build(name: str, cfg: ScoringConfig):
    """The metric, with random weights of the real architecture when its files are absent."""
    try:
        return get_metric(name, cfg), "real"
    except WeightsNotFoundError:
        net = VGG19Features()
        return (StyleLoss(cfg, net) if name == "style" else VGGSWD(cfg, net)), "random"
    except Exception:  # noqa: BLE001 - CLIP files absent: time a random ViT-B/32 instead
        import transformers
        model = transformers.CLIPModel(transformers.CLIPConfig())
        proc = transformers.CLIPImageProcessor(size={"shortest_edge": 224},
                                               crop_size={"height": 224, "width": 224})
        return ClipSimilarity(cfg, model, proc), "random"


def time_metric(name: str, cfg: ScoringConfig, repeats: int) -> None:
    metric, weights = build(name, cfg)
    gen = torch.Generator().manual_seed(0)
    target = torch.rand(1, 3, 512, 512, generator=gen)
    cands = torch.rand(4, 3, 512, 512, generator=gen)
    t0 = time.perf_counter()
    scorer = Scorer(metric, target, cfg)
    describe_s = time.perf_counter() - t0
    scorer.score_tensor(cands[:1])  # warm-up
    rates = {}
    for batch in (1, 4):
        t0 = time.perf_counter()
        for _ in range(repeats):
            scorer.score_tensor(cands[:batch])
        rates[batch] = batch * repeats / (time.perf_counter() - t0)
    step = 1.0 / rates[1]
    emit(bench="metric", metric=scorer.name, weights=weights, size=512,
         target_describe_s=round(describe_s, 3),
         images_per_s_batch1=round(rates[1], 3), images_per_s_batch4=round(rates[4], 3),
         s_per_mcmc_step=round(step, 3),
         share_of_step_vs_render=[round(step / (step + r), 3) for r in RENDER_S],
         **environment())


def environment() -> dict:
    return {"torch": torch.__version__, "threads": torch.get_num_threads(),
            "cpu": platform.processor() or platform.machine(), "device": "cpu"}


def photo_ranking(folder: Path, shift: int) -> None:
    photos = [load_image(p) for p in sorted(folder.glob("*.png"))]
    if len(photos) < 4:
        return
    cfg = ScoringConfig(swd_octave_shift=shift)
    metric = PyramidSWD(cfg, colour=True)
    t0 = time.perf_counter()
    desc = {}

    def d(key, image):
        if key not in desc:
            desc[key] = metric.describe(to_batch(image, 512))
        return desc[key]

    n = len(photos)
    side, half = [min(p.shape[-2:]) * 5 // 8 for p in photos], [min(p.shape[-2:]) // 2
                                                              for p in photos]
    protocols = {
        "same-size-crops": lambda i, j: (d(("s", i), photos[i][:, :side[i], :side[i]]),
                                         d(("e", j), photos[j][:, -side[j]:, -side[j]:])),
        "photo-vs-half-crop": lambda i, j: (d(("f", i), photos[i]),
                                            d(("h", i), photos[i][:, :half[i], :half[i]])
                                            if i == j else d(("f", j), photos[j])),
        "half-crop-vs-photos": lambda i, j: (d(("h", i), photos[i][:, :half[i], :half[i]]),
                                             d(("f", j), photos[j])),
    }
    for name, pair in protocols.items():
        wins = 0
        for i in range(n):
            pos = metric.distance(*pair(i, i)).item()
            wins += sum(pos < metric.distance(*pair(i, j)).item() for j in range(n) if j != i)
        emit(bench="photo-ranking", metric="texture-swd", protocol=name, octave_shift=shift,
             photos=n, wins=wins, comparisons=n * (n - 1),
             rate=round(wins / (n * (n - 1)), 3), seconds=round(time.perf_counter() - t0, 1))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--photos", type=Path,
                    default=Path(__file__).resolve().parents[1].parent / "shared" / "photos")
    ap.add_argument("--no-photos", action="store_true")
    ap.add_argument("--metrics",
                    default="appearance,style,texture-swd,swd-pyramid,swd-vgg19,clip")
    args = ap.parse_args()
    cfg = ScoringConfig.from_settings(load_settings())
    with tempfile.TemporaryDirectory():
        for name in args.metrics.split(","):
            time_metric(name, cfg, args.repeats)
    if not args.no_photos and args.photos.is_dir():
        for shift in (1, 0):
            photo_ranking(args.photos, shift)


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""A measured try for issue 17: Gram matrices of a random-filter CNN (Ustyuzhaninov et al.
2016: one convolution layer of random filters of several sizes, ReLU, Gram matrices) as a
texture term beside ``appearance``, scored for agreement with the judged set.

    .venv/bin/python bench/judged_random_cnn.py RENDERS [--modes lab,lumnorm,rgb]

``RENDERS`` is a folder of ``<stem>.jpg`` library renders at the ranking preset (as
``bench/judged.py`` makes them). Per photo the two distances are put on one scale (each row's
median subtracted, divided by its standard deviation) and summed with a weight ``w`` on the
Gram term. Inputs: ``lab`` (CIELAB, L* less its median outside the highlight disk, /30),
``lumnorm`` (CIELAB less its mean, divided by the L* standard deviation: structure without
the image's colour or contrast), ``rgb`` (sRGB - 0.5). Filters: 48 per size of 3, 5, 7, 11,
15, 23 px, zero-mean, unit norm, fixed seed; two scales (256 and 128 px); Gram distance
``|G_a - G_b| / (|G_a| + |G_b|)`` averaged over sizes and scales; pixels in the centred
highlight disk (0.18 x side) left out at 256 px. Not shipped (BENCHMARKS, "Metric agreement").
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import torch
import torch.nn.functional as F  # noqa: N812

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.scoring import ScoringConfig, get_metric  # noqa: E402
from matfarm.scoring.agreement import agreement, distance_table, load_judged  # noqa: E402
from matfarm.scoring.appearance import outside_disk, srgb_to_lab  # noqa: E402
from matfarm.scoring.images import load_image, to_batch  # noqa: E402

SIZES = (3, 5, 7, 11, 15, 23)
FILTERS = 48
RADIUS = 0.18


def random_filters(seed: int = 123) -> list[torch.Tensor]:
    """One bank of zero-mean, unit-norm random filters per size."""
    gen = torch.Generator().manual_seed(seed)
    out = []
    for s in SIZES:
        w = torch.randn(FILTERS, 3, s, s, generator=gen, dtype=torch.float64)
        w -= w.mean(dim=(1, 2, 3), keepdim=True)
        out.append(w / w.flatten(1).norm(dim=1).view(-1, 1, 1, 1))
    return out


def prepare(image: torch.Tensor, mode: str, size: int = 256) -> torch.Tensor:
    """The network's input for ``mode`` (module docstring)."""
    x = to_batch(image, size).double()
    if mode == "rgb":
        return x - 0.5
    lab = srgb_to_lab(x)
    if mode == "lab":
        keep = outside_disk(size, size, RADIUS, 1)
        lab[:, 0] -= torch.quantile(lab[:, 0].flatten(1)[:, keep], 0.5, dim=1).view(-1, 1, 1)
        return lab / 30.0
    lab = lab - lab.mean(dim=(2, 3), keepdim=True)
    return lab / lab[:, :1].std().clamp_min(1e-3)


def grams(image: torch.Tensor, mode: str, bank: list[torch.Tensor]) -> list[torch.Tensor]:
    """Gram matrices per filter size and scale."""
    x = prepare(image, mode)
    out = []
    for scale in range(2):
        for w in bank:
            if w.shape[-1] > x.shape[-1] // 2:
                continue
            f = F.relu(F.conv2d(x, w))
            keep = outside_disk(f.shape[-2], f.shape[-1], RADIUS if scale == 0 else 0.0, 1)
            ff = f.flatten(2)[:, :, keep]
            out.append((ff @ ff.transpose(1, 2) / ff.shape[-1])[0])
        x = F.avg_pool2d(x, 2)
    return out


def gram_distance(a: list[torch.Tensor], b: list[torch.Tensor]) -> float:
    return sum(((ga - gb).norm() / (ga.norm() + gb.norm() + 1e-9)).item()
               for ga, gb in zip(a, b, strict=True)) / len(a)


def standardised(table: dict[str, dict[str, float]]) -> dict[str, dict[str, float]]:
    out = {}
    for photo, row in table.items():
        v = torch.tensor(list(row.values()), dtype=torch.float64)
        med, std = v.median().item(), v.std().item()
        out[photo] = {m: (x - med) / std for m, x in row.items()}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("renders", type=Path)
    ap.add_argument("--modes", default="lab,lumnorm,rgb")
    ap.add_argument("--weights", default="0.25,0.5,1,2")
    args = ap.parse_args()
    judged = load_judged(ROOT / "tests" / "data" / "judged" / "photos.json")
    photos_dir = ROOT.parent / "shared" / "photos"
    photos = {p.photo: load_image(photos_dir / f"{p.photo}.png") for p in judged.photos}
    mats = {m: load_image(args.renders / f"{m}.jpg") for m in judged.materials}

    def row(name: str, table: dict[str, dict[str, float]], seconds: float = 0.0) -> None:
        agr = agreement(judged, table, name)
        print(json.dumps({"metric": name, "top1": round(agr.top(1), 3),  # noqa: T201
                          "top3": round(agr.top(3), 3),
                          "triplets": f"{agr.triplets_right}/{agr.triplets_total}",
                          "hit_ranks": [p.hit_rank for p in agr.photos],
                          "seconds": round(seconds, 1)}), flush=True)

    app = distance_table(get_metric("appearance", ScoringConfig()), photos, mats, 512)
    row("appearance", app)
    bank = random_filters()
    for mode in args.modes.split(","):
        t0 = time.perf_counter()
        md = {m: grams(v, mode, bank) for m, v in mats.items()}
        pd = {p: grams(v, mode, bank) for p, v in photos.items()}
        gram = {p: {m: gram_distance(pd[p], md[m]) for m in mats} for p in photos}
        row(f"gram-{mode}", gram, time.perf_counter() - t0)
        za, zg = standardised(app), standardised(gram)
        for w in (float(x) for x in args.weights.split(",")):
            row(f"appearance+{w:g}*gram-{mode}",
                {p: {m: za[p][m] + w * zg[p][m] for m in mats} for p in photos})


if __name__ == "__main__":
    main()

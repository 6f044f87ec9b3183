# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm score TARGET CANDIDATE... [--metric NAME] [--json]``.

Scores every candidate image against the target with one metric (default ``auto``: the
paper's ``style`` where the VGG19 weights are present, else the weights-free ``appearance``,
which needs no downloaded weights). Images of any format PIL reads are centre-cropped to
their largest square and resized (antialiased bicubic) to 512x512, the paper's input size.
Each candidate gets one output line; with ``--json`` a JSON object
``{"target", "candidate", "metric", "value", "higher_is_better", "rank"}`` (rank 1 = best).

Metrics: style (paper's VGG19 style loss; needs MATFARM_VGG19_WEIGHTS or the torch hub cache),
appearance (weights-free, colour-aware), texture-swd, swd (VGG19 features if weights exist,
else pyramid patches; the output names which), swd-vgg19, swd-pyramid, clip (needs a local
CLIP model, MATFARM_CLIP_DIR).
Exit code: 0 scored, 2 bad arguments or unreadable images, 3 metric not available here.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from matfarm.errors import InputError
from matfarm.settings import load_settings


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    from matfarm.scoring.metrics import METRICS

    p = sub.add_parser(name, help="score candidate images against a target image",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("target", type=Path, metavar="TARGET")
    p.add_argument("candidates", nargs="+", type=Path, metavar="CANDIDATE")
    p.add_argument("--metric", choices=["auto", *sorted(METRICS)], default="auto",
                   help="metric (default: auto, the pipeline's choice: style where the VGG19"
                        " weights are present, else appearance)")
    p.add_argument("--json", action="store_true", help="print one JSON object per candidate")
    p.add_argument("--device", help="torch device, e.g. cpu or cuda:0 (default: cpu)")


def _ranks(values: tuple[float, ...], higher_is_better: bool) -> list[int]:
    order = sorted(range(len(values)), key=values.__getitem__, reverse=higher_is_better)
    ranks = [0] * len(values)
    for rank, index in enumerate(order, start=1):
        ranks[index] = rank
    return ranks


def run(args: argparse.Namespace) -> int:
    """Score the candidates; print one line each; return the exit code."""
    from matfarm.scoring import (
        MetricUnavailableError,
        Scorer,
        ScoringConfig,
        ScoringError,
        choose_metric,
    )
    from matfarm.scoring.images import load_image

    cfg = ScoringConfig.from_settings(load_settings(), device=args.device)
    try:
        target = load_image(args.target)
        candidates = [load_image(path) for path in args.candidates]
        result = Scorer(choose_metric(args.metric, cfg), target, cfg).score(candidates)
    except MetricUnavailableError as err:
        sys.stderr.write(f"matfarm score: {err}\n")
        return 3
    except (InputError, ScoringError) as err:
        sys.stderr.write(f"matfarm score: {err}\n")
        return 2
    ranks = _ranks(result.values, result.higher_is_better)
    for path, value, rank in zip(args.candidates, result.values, ranks, strict=True):
        line = {"target": str(args.target), "candidate": str(path), "metric": result.name,
                "value": value, "higher_is_better": result.higher_is_better, "rank": rank}
        sys.stdout.write((json.dumps(line) if args.json else
                          f"{path}: {result.name} = {value:.6g} (rank {rank})") + "\n")
    return 0

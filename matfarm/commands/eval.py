# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm eval DATASET --out DIR [--protocol paper|tight] [--config NAME:key=v,...]...``.

Runs every image of DATASET (a folder of images, or a JSON-lines manifest with ``image`` and
optional ``program`` (ground truth), ``id`` and ``tags``) through the pipeline once per
configuration, several images at once on the farm, and writes ``report.md`` (rows per
configuration; columns style loss, SWD, CLIP, correctness, time per image), ``metrics.csv``
(one row per run) and ``report.html`` (a gallery). A metric that cannot run here (no VGG19
weights, no local CLIP model) is listed as missing, never replaced by another.

Configurations: each ``--config`` is ``NAME`` or ``NAME:key=value,...`` with JobSpec fields
(``sampler``, ``model``, ``n``, ``k``, ``mcmc_iters``, ``seed``, ``metric``...) plus
``protocol=paper|tight`` (N=50/K=20 or N=20/K=4) and ``mcmc=on|off``, over the options given
here. Without one, a single configuration named after the sampler runs. Example, the paper's
ablation: ``--config lib --config lib-tight:protocol=tight --config lib-nomcmc:mcmc=off``.
Running the same command again on the same DIR resumes: finished runs are not redone.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from matfarm.commands.batchcli import add_farm_options, check_farm_options, run_on_farm
from matfarm.errors import MatfarmError
from matfarm.samplers.registry import SAMPLERS


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="evaluate configurations on a data set (paper's protocol)",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dataset", type=Path, metavar="DATASET")
    p.add_argument("--out", type=Path, required=True, metavar="DIR")
    p.add_argument("--protocol", choices=("paper", "tight"), default="paper",
                   help="N/K: paper (50/20) or tight (20/4)")
    p.add_argument("--config", action="append", default=[], metavar="NAME[:k=v,...]",
                   help="a configuration (repeatable)")
    p.add_argument("--mcmc", choices=("on", "off"), default="on")
    p.add_argument("--mcmc-iters", type=int, default=200)
    p.add_argument("--sampler", default="library", choices=SAMPLERS)
    p.add_argument("--model", default=None, metavar="PATH")
    p.add_argument("--metric", default="auto", help="selection metric")
    p.add_argument("--eval-metrics", default="style,swd,clip",
                   help="evaluation metrics, comma-separated (default: %(default)s)")
    p.add_argument("--preset", default="default", help="render preset")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--top", type=int, default=3, help="top candidates in the gallery")
    add_farm_options(p)


def eval_spec(args: argparse.Namespace) -> Any:
    """The EvalSpec the options describe (InputError when they are wrong)."""
    from matfarm.jobs.evaluate import EvalConfig, EvalSpec, apply_fields, config_spec
    from matfarm.jobs.models import JobSpec

    base = apply_fields(JobSpec(), {"protocol": args.protocol, "mcmc": args.mcmc,
                                    "mcmc_iters": args.mcmc_iters if args.mcmc == "on" else 0,
                                    "sampler": args.sampler, "model": args.model,
                                    "metric": args.metric, "preset": args.preset,
                                    "seed": args.seed})
    configs = [config_spec(base, text) for text in args.config] or \
        [EvalConfig(name=args.sampler, spec=base)]
    metrics = [m.strip() for m in args.eval_metrics.split(",") if m.strip()]
    return EvalSpec(configs=configs, metrics=metrics, top=args.top).check()


def run(args: argparse.Namespace) -> int:
    """Run or resume the evaluation; 0 all runs done, 1 some failed, 2 bad input."""
    from matfarm.jobs.evaluate import evaluate, load_dataset

    try:
        check_farm_options(args)
        spec = eval_spec(args)
        load_dataset(args.dataset)  # a malformed data set fails before any worker starts
    except MatfarmError as err:
        sys.stderr.write(f"matfarm eval: {err}\n")
        return 2
    summary = run_on_farm("eval", args, spec.configs[0].spec.preset,
                          lambda farm, bar, parallel: evaluate(
                              args.dataset, spec, farm, args.out, bar, parallel,
                              args.retry_failed))
    if summary is None:
        return 2
    sys.stdout.write((args.out / "report.md").read_text(encoding="utf-8"))
    sys.stdout.write(f"\nreport: {args.out / 'report.md'}, {args.out / 'report.html'},"
                     f" {args.out / 'metrics.csv'}\n")
    return 1 if summary["failed"] else 0

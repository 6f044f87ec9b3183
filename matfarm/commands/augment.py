# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm augment PROGRAMS... --variants V --out DIR``: the paper's data-set augmentation.

Every ``.py`` material program given (or under a folder given, recursively) gets up to V
parameter-space variations that render valid, are not too small next to the original and are
no duplicates of each other (REFERENCE 8.3), rendered on the farm. DIR receives
``data/<material>/`` (``orig.py``/``.jpg`` and ``var_00000.py``/``.jpg``... in the
``vlmaterial`` dialect), the training conversations ``train.jsonl``, ``val.jsonl``,
``test.jsonl`` and ``manifest.jsonl`` (split by material, REFERENCE 8.4) and
``summary.json``. Run again on the same DIR to resume: finished materials are not redone.
See docs/augment.md.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from matfarm.commands import batchcli
from matfarm.errors import MatfarmError


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    from matfarm.workers.settings import PRESETS

    p = sub.add_parser(name, help="parameter-space variations of material programs, packaged"
                       " for fine-tuning", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("programs", type=Path, nargs="+", metavar="PROGRAMS",
                   help="material programs (.py) or folders of them")
    p.add_argument("--variants", type=int, default=10,
                   help="variations to accept per material (default 10)")
    p.add_argument("--out", type=Path, required=True, metavar="DIR")
    p.add_argument("--max-trials", type=int, default=50,
                   help="trials per material at most (default 50)")
    p.add_argument("--seed", type=int, default=0, help="seed of the variations (default 0)")
    p.add_argument("--preset", choices=sorted(PRESETS), default="default",
                   help="render preset (default: default)")
    batchcli.add_farm_options(p)


def _prepare(args: argparse.Namespace) -> tuple[Any, Any]:
    """(spec, token counter); MatfarmError for bad arguments, before any worker starts."""
    from matfarm.jobs.augment import AugmentSpec
    from matfarm.jobs.batch import PROGRAM_SUFFIXES, check_batch_folder, collect
    from matfarm.materials.tokens import token_counter
    from matfarm.settings import load_settings

    spec = AugmentSpec(variants=args.variants, max_trials=args.max_trials, seed=args.seed,
                       preset=args.preset).check()
    batchcli.check_farm_options(args)
    collect(args.programs, PROGRAM_SUFFIXES)
    counter = token_counter(load_settings().tokenizer)
    check_batch_folder(args.out, "augment", {**spec.to_dict(), "token_counter": counter.name})
    return spec, counter


def run(args: argparse.Namespace) -> int:
    """Augment; 0 when every material produced data, 1 when some failed, 2 on bad input."""
    from matfarm.jobs.augment import augment

    try:
        spec, counter = _prepare(args)
    except MatfarmError as err:
        sys.stderr.write(f"matfarm augment: {err}\n")
        return 2
    summary = batchcli.run_on_farm(
        "augment", args, spec.preset,
        lambda farm, bar, parallel: augment(args.programs, spec, farm, args.out, progress=bar,
                                            retry_failed=args.retry_failed,
                                            parallel=parallel, counter=counter))
    if summary is None:
        return 2
    sys.stdout.write(table(summary, args.out))
    return 0 if summary["failed"] == 0 else 1


def table(summary: dict[str, Any], out: Path) -> str:
    """The end-of-run summary as aligned rows."""
    lines = summary["lines"]
    rows = [("materials", f"{summary['done']} done, {summary['failed']} failed"
             f" ({summary['resumed']} from before) of {summary['materials']}"),
            ("variations", f"{summary['variations']} from {summary['trials']} trials"
             f" ({summary['aborted_early']} materials stopped early)")]
    rows += [(f"rejected: {k}", str(v)) for k, v in summary["rejected"].items()]
    rows.append(("conversations", ", ".join(f"{k} {v}" for k, v in lines.items())))
    exact = ("exact counts" if summary["token_counter_exact"] else
             "counts are estimates; set MATFARM_TOKENIZER for exact ones")
    rows.append(("token counter", f"{summary['token_counter']} ({exact})"))
    rows += [(f"failed: {k}", v) for k, v in summary["failures"].items()]
    rows.append(("outputs", f"{out} (manifest.jsonl, train/val/test.jsonl, summary.json)"))
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"  {k:<{width}}  {v}" for k, v in rows) + "\n"

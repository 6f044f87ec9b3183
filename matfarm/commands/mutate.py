# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm mutate PROGRAM.py --mode MODE --seed S [--count C] --out DIR``.

Modes: ``aug``, ``mcmc`` (the paper's), ``aug-relevant``, ``mcmc-fast`` (relevant parameters
only, docs/mcmc.md).

Writes C perturbed versions of a material (REFERENCE 4): ``aug`` is VLMaterial's data-set
augmentation (+-25 %, random hue, defaults drawn with probability 0.2, the 2,048-token
budget), ``mcmc`` one MCMC proposal each (about 10 % of the parameters, +-20 %). Variant i
uses the generator seeded with (S, i), so a variant does not depend on C. The dialect follows
the input (a 3.3 program gives ``vlmaterial`` programs, anything else ``named``) unless
``--dialect`` says otherwise. ``mutations.jsonl`` in DIR lists each variant's changed
parameters; ``--validate`` also renders every variant and reports how many are valid.
"""

from __future__ import annotations

import argparse
import json
import sys
import uuid
from pathlib import Path
from typing import Any

from matfarm.commands.programs import Described, add_input_options, describe_inputs, warn
from matfarm.errors import MatfarmError


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="write perturbed versions of a material",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", type=Path, metavar="PROGRAM.py|IN.blend")
    p.add_argument("--mode", choices=("aug", "mcmc", "aug-relevant", "mcmc-fast"),
                   required=True)
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--count", type=int, default=1)
    p.add_argument("--out", type=Path, required=True, metavar="DIR")
    p.add_argument("--dialect", choices=("auto", "named", "vlmaterial"), default="auto")
    p.add_argument("--validate", action="store_true",
                   help="render every variant (default preset) and report validity")
    add_input_options(p)


def _variants(item: Described, args: argparse.Namespace) -> list[dict[str, Any]]:
    import numpy as np

    from matfarm.materials.downgrade import to_33
    from matfarm.materials.mutate import MODES, mutate
    from matfarm.materials.tokens import token_counter
    from matfarm.materials.transpile import write_program
    from matfarm.settings import load_settings

    dialect = args.dialect
    if dialect == "auto":
        dialect = "vlmaterial" if item.program_graph is not None else "named"
    graph = item.graph.without_reroutes()
    if dialect == "vlmaterial":
        down = to_33(item.program_graph or graph)
        graph = down.graph
        for note in down.approximations:
            warn("mutate", f"approximation: {note}")
    mode = MODES[args.mode]
    counter = token_counter(load_settings().tokenizer)

    def text(g: Any) -> str:
        return write_program(g, dialect, g if dialect == "vlmaterial" else None)[0]

    fits = None
    if mode.token_budget is not None:
        fits = lambda g: counter.count(text(g)) <= mode.token_budget  # noqa: E731
    out = []
    for i in range(args.count):
        rng = np.random.default_rng([args.seed, i])
        m = mutate(graph, rng, mode, fits=fits)
        source = text(m.graph)
        out.append({"index": i, "source": source, "mode": mode.name, "seed": args.seed,
                    "dialect": dialect, "drawn": len(m.drawn), "changed": m.changed,
                    "reset": m.reset, "tokens": counter.count(source),
                    "token_counter": counter.name})
    return out


def _validate(variants: list[dict[str, Any]]) -> None:
    from matfarm.settings import load_settings
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.supervisor import Supervisor, WorkerSettings

    env = load_settings()
    with Supervisor(WorkerSettings.from_settings(env)) as sup:
        for v in variants:
            res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=v["source"]))
            v.update(valid=res.valid, error_kind=res.error_kind, reason=res.reason,
                     jpeg_bytes=res.jpeg_bytes)


def run(args: argparse.Namespace) -> int:
    """Write the variants; 0 on success, 1 when the input fails, 2 on bad input."""
    if args.count < 1:
        warn("mutate", "--count must be at least 1")
        return 2
    try:
        (item,) = describe_inputs([args.program], args.source_dialect, args.material)
        if not isinstance(item, Described):
            warn("mutate", f"{args.program}: {item}")
            return 1
        variants = _variants(item, args)
        if args.validate:
            _validate(variants)
    except MatfarmError as err:
        warn("mutate", str(err))
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "mutations.jsonl", "a", encoding="utf-8") as log:
        for v in variants:
            path = args.out / f"{args.program.stem}-{v['mode']}-{args.seed}-{v['index']:03d}.py"
            path.write_text(v.pop("source"), encoding="utf-8")
            v["file"] = path.name
            log.write(json.dumps(v) + "\n")
    if args.validate:
        ok = sum(1 for v in variants if v["valid"])
        sys.stdout.write(f"{ok}/{len(variants)} variants valid\n")
    sys.stdout.write(f"{len(variants)} variants in {args.out}\n")
    return 0

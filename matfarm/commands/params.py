# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm params PROGRAM.py|IN.blend [--json] [--current]``.

Lists a material's parameter space: every unlinked input value, node attribute, colour-ramp
field and stop, and curve point, with its id, type, value, default, range or choices, and
whether mutations may change it. A 3.3 (VLMaterial) program is listed in its own 3.3 terms;
``--current`` lists the tree it becomes in the running Blender instead.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from matfarm.commands.programs import Described, add_input_options, describe_inputs, warn
from matfarm.errors import MatfarmError


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="list a material's parameters", description=__doc__,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", type=Path, metavar="PROGRAM.py|IN.blend")
    p.add_argument("--json", action="store_true", help="one JSON document on stdout")
    p.add_argument("--current", action="store_true",
                   help="the running Blender's tree, not the 3.3 program's own terms")
    add_input_options(p)


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, list):
        return "[" + ", ".join(_fmt(v) for v in value) + "]"
    return str(value)


def run(args: argparse.Namespace) -> int:
    """Print the parameters; 0 on success, 1 when the input fails, 2 on bad input."""
    from matfarm.materials.params import parameter_space

    try:
        (item,) = describe_inputs([args.program], args.source_dialect, args.material)
    except MatfarmError as err:
        warn("params", str(err))
        return 2
    if not isinstance(item, Described):
        warn("params", f"{args.program}: {item}")
        return 1
    graph = item.level(args.current)
    space = parameter_space(graph)
    if args.json:
        doc = {"program": str(args.program), "blender": graph.blender,
               "count": len(space), "mutable": sum(p.mutable for p in space),
               "params": [p.to_json() for p in space]}
        sys.stdout.write(json.dumps(doc, indent=1) + "\n")
        return 0
    width = max((len(p.id) for p in space), default=10)
    for p in space:
        extra = (f"[{_fmt(p.range[0])}, {_fmt(p.range[1])}]" if p.range else
                 "{" + ", ".join(p.items) + "}" if p.items else "")
        flag = "" if p.mutable else f"  (fixed: {p.note})"
        mark = " " if p.at_default else "*"
        sys.stdout.write(f"{mark} {p.id:<{width}}  {p.type:<6} {_fmt(p.value)}  {extra}{flag}\n")
    sys.stdout.write(f"{len(space)} parameters, {sum(p.mutable for p in space)} mutable,"
                     f" {sum(not p.at_default for p in space)} off their defaults (*);"
                     f" Blender {graph.blender}\n")
    return 0

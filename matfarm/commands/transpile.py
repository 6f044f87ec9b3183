# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm transpile IN.py|IN.blend --out OUT.py [--dialect named|vlmaterial]``.

Runs the program (sandboxed, in a Blender worker, without rendering) or appends the material
from a ``.blend`` file (``--material NAME``, default the first by name; no scripts run, script
and image nodes refused), reads the node tree back and writes it as a program:

- ``named`` (default): current-Blender socket identifiers, nodes in DFS order from the
  output, every non-default value; a 3.3 program comes out with its 3.3 conversions applied;
- ``vlmaterial``: VLMaterial's training format (3.3 node types and socket indices, only
  non-default values, the paper's rounding). A 3.3 program is written from its own graph,
  losslessly; a current-API program or .blend material is mapped back to 3.3 and whatever
  3.3 cannot express is listed as a warning (``--strict``: an error, nothing written).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from matfarm.commands.programs import Described, add_input_options, describe_inputs, warn
from matfarm.errors import MatfarmError


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="rewrite a program or .blend material as a program",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", type=Path, metavar="IN.py|IN.blend")
    p.add_argument("--out", type=Path, required=True, metavar="OUT.py")
    p.add_argument("--dialect", choices=("named", "vlmaterial"), default="named")
    p.add_argument("--strict", action="store_true",
                   help="vlmaterial: fail instead of leaving out what Blender 3.3 cannot express")
    add_input_options(p)


def run(args: argparse.Namespace) -> int:
    """Transpile; 0 on success, 1 when the input fails, 2 on bad input."""
    from matfarm.materials.transpile import write_program

    try:
        (item,) = describe_inputs([args.program], args.source_dialect, args.material)
    except MatfarmError as err:
        warn("transpile", str(err))
        return 2
    if not isinstance(item, Described):
        warn("transpile", f"{args.program}: {item}")
        return 1
    try:
        text, notes = write_program(item.graph.without_reroutes(), args.dialect,
                                    item.program_graph)
    except MatfarmError as err:
        warn("transpile", f"{args.program}: {err}")
        return 1
    for note in notes:
        warn("transpile", f"approximation: {note}")
    if notes and args.strict:
        warn("transpile", f"{len(notes)} approximation(s) with --strict: nothing written")
        return 1
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text, encoding="utf-8")
    sys.stdout.write(f"{args.out}\n")
    return 0

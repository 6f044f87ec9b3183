# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm transpile IN.py --out OUT.py [--dialect named]``.

Runs the program (sandboxed, in a Blender worker, without rendering), reads back the node tree
it built and writes it as a ``named``-dialect program: current-Blender socket identifiers, nodes
in DFS order from the output, every non-default value. A 3.3 program comes out with its 3.3
conversions applied. (The ``vlmaterial`` dialect and ``.blend`` inputs are not implemented yet.)
"""

from __future__ import annotations

import argparse
import sys
import uuid
from pathlib import Path
from typing import Any

from matfarm.errors import MatfarmError
from matfarm.settings import load_settings


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="rewrite a program as a named-dialect program",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", type=Path, metavar="IN.py")
    p.add_argument("--out", type=Path, required=True, metavar="OUT.py")
    p.add_argument("--dialect", choices=("named",), default="named")
    p.add_argument("--source-dialect", choices=("auto", "3.3", "5.0"), default="auto",
                   help="Blender API the input targets (auto: header, else 3.3)")


def run(args: argparse.Namespace) -> int:
    """Transpile; 0 on success, 1 when the program fails, 2 on bad input."""
    from matfarm.materials.transpile import to_named
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.supervisor import Supervisor, WorkerSettings

    try:
        source = args.program.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        sys.stderr.write(f"matfarm transpile: {args.program}: {err}\n")
        return 2
    env = load_settings()
    try:
        with Supervisor(WorkerSettings(group_library=env.node_groups,
                                       python=env.worker_python)) as sup:
            res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=source,
                                           dialect=args.source_dialect, render=False,
                                           describe=True))
    except MatfarmError as err:
        sys.stderr.write(f"matfarm transpile: {err}\n")
        return 2
    if res.graph is None:
        sys.stderr.write(f"matfarm transpile: {args.program}: {res.error_kind}: {res.reason}\n")
        return 1
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(to_named(res.graph), encoding="utf-8")
    return 0

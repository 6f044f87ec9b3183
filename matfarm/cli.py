# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``matfarm`` command line."""

from __future__ import annotations

import argparse
import logging
import sys

from matfarm import __version__
from matfarm.commands import augment as augment_cmd
from matfarm.commands import cluster as cluster_cmd
from matfarm.commands import eval as eval_cmd
from matfarm.commands import library as library_cmd
from matfarm.commands import model as model_cmd
from matfarm.commands import mutate as mutate_cmd
from matfarm.commands import params as params_cmd
from matfarm.commands import render as render_cmd
from matfarm.commands import run as run_cmd
from matfarm.commands import score as score_cmd
from matfarm.commands import serve as serve_cmd
from matfarm.commands import submit as submit_cmd
from matfarm.commands import token as token_cmd
from matfarm.commands import transpile as transpile_cmd
from matfarm.errors import ConfigError

COMMANDS = {"render": render_cmd, "transpile": transpile_cmd, "params": params_cmd,
            "mutate": mutate_cmd, "score": score_cmd, "run": run_cmd, "model": model_cmd,
            "serve": serve_cmd, "runner": serve_cmd, "submit": submit_cmd, "status": submit_cmd,
            "token": token_cmd, "eval": eval_cmd, "augment": augment_cmd, "library": library_cmd,
            "cluster": cluster_cmd}


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    parser = argparse.ArgumentParser(
        prog="matfarm", description="Turn material photos into editable Blender materials.")
    parser.add_argument("--version", action="version", version=f"matfarm {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress to stderr")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, module in COMMANDS.items():
        module.add_parser(sub, name)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit code."""
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.INFO if args.verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    try:
        return COMMANDS[args.command].run(args)
    except ConfigError as err:  # a bad MATFARM_* setting: one clear line, not a traceback
        sys.stderr.write(f"matfarm {args.command}: {err}\n")
        return 2


if __name__ == "__main__":
    sys.exit(main())

# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared by the batch commands (``eval``, ``library build``, ``augment``): farm options, the
farm itself and a batch progress bar."""

from __future__ import annotations

import argparse
import asyncio
import sys
from collections.abc import Awaitable, Callable
from typing import Any

from matfarm.commands.progress import BatchBar
from matfarm.errors import MatfarmError


def add_farm_options(p: Any) -> None:
    """Options every batch command takes."""
    p.add_argument("--workers", type=int, default=None,
                   help="render workers (default: one per 4 CPU cores, at least one)")
    p.add_argument("--parallel", type=int, default=None,
                   help="items run at once (default: twice the workers)")
    p.add_argument("--sampler-replicas", type=int, default=None,
                   help="sampler replicas (default: MATFARM_SAMPLER_REPLICAS or 1)")
    p.add_argument("--retry-failed", action="store_true",
                   help="on resume, run the items that failed before again")
    p.add_argument("--local", action="store_true", help="no Ray: workers in this process")


def check_farm_options(args: argparse.Namespace) -> None:
    """Raise MatfarmError for farm options out of bounds."""
    for name in ("workers", "parallel", "sampler_replicas"):
        value = getattr(args, name, None)
        if value is not None and value < 1:
            raise MatfarmError(f"--{name.replace('_', '-')} must be at least 1")


def open_farm(args: argparse.Namespace, preset: str = "default") -> tuple[Any, Any]:
    """(farm, stop): the farm ``matfarm run`` would use, with a scorer slot for each of
    :func:`parallel_of` items at once; call ``stop`` (when not None) and ``farm.pool.close()``
    at the end."""
    from matfarm.commands.run import _farm
    from matfarm.workers.settings import PRESETS

    return _farm(args, PRESETS[preset], jobs=parallel_of(args))


def parallel_of(args: argparse.Namespace, farm: Any = None) -> int:
    """Items at once: ``--parallel``, or twice the render workers."""
    import os

    from matfarm.cluster.resources import worker_plan

    if args.parallel:
        return args.parallel
    workers = farm.pool.size if farm is not None else \
        worker_plan(os.cpu_count() or 1, args.workers)[0]
    return max(1, 2 * workers)


def run_on_farm(command: str, args: argparse.Namespace, preset: str,
                start: Callable[[Any, BatchBar, int], Awaitable[dict[str, Any]]]
                ) -> dict[str, Any] | None:
    """Open the farm, run ``start(farm, bar, parallel)`` to its end and close the farm; the
    summary, or None after writing ``matfarm COMMAND: error`` (bad input found late)."""
    farm, stop = open_farm(args, preset)
    bar = BatchBar(command)
    try:
        return asyncio.run(start(farm, bar, parallel_of(args, farm)))
    except MatfarmError as err:
        bar.end()
        sys.stderr.write(f"matfarm {command}: {err}\n")
        return None
    finally:
        bar.end()
        farm.pool.close()
        if stop is not None:
            stop()

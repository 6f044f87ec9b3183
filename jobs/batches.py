# SPDX-License-Identifier: GPL-3.0-or-later
"""The three batch kinds behind one interface, for the job service.

A batch job's artifact folder holds ``inputs/`` (the uploaded files, relative paths kept) and
``output/`` (what the batch command writes). :func:`batch_spec` checks a spec as the API takes
it; :func:`run_batch` runs (or resumes: the output folder's ledger) the batch on a farm.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import msgspec

from matfarm.errors import InputError
from matfarm.jobs.events import Progress, quiet

KINDS = ("eval", "library", "augment")
MANIFEST = "manifest.jsonl"


def _spec_type(kind: str) -> Any:
    if kind == "eval":
        from matfarm.jobs.evaluate import EvalSpec
        return EvalSpec
    if kind == "library":
        from matfarm.jobs.asset_library import LibrarySpec
        return LibrarySpec
    if kind == "augment":
        from matfarm.jobs.augment import AugmentSpec
        return AugmentSpec
    raise InputError(f"kind must be one of {', '.join(KINDS)}")


def batch_spec(kind: str, raw: dict[str, Any]) -> Any:
    """The checked spec of a ``kind`` batch from its JSON form.

    Raises:
        InputError: Unknown kind or fields, or values out of bounds.
    """
    cls = _spec_type(kind)
    try:
        spec = msgspec.convert(raw, cls)
    except msgspec.ValidationError as err:
        raise InputError(f"{kind} spec: {err}") from err
    spec.check()
    return spec


def job_specs(kind: str, spec: Any) -> list[Any]:
    """The pipeline job specs a batch runs (their models need resolving by the server)."""
    if kind == "eval":
        return [c.spec for c in spec.configs]
    if kind == "library":
        return [spec.job]
    return []


def with_job_specs(kind: str, spec: Any, specs: list[Any]) -> Any:
    """``spec`` with its pipeline job specs replaced by ``specs`` (same order)."""
    if kind == "eval":
        configs = [msgspec.structs.replace(c, spec=s)
                   for c, s in zip(spec.configs, specs, strict=True)]
        return msgspec.structs.replace(spec, configs=configs)
    if kind == "library":
        return msgspec.structs.replace(spec, job=specs[0])
    return spec


async def run_batch(kind: str, spec: Any, inputs: Path, farm: Any, out: Path,
                    progress: Progress = quiet, parallel: int | None = None
                    ) -> dict[str, Any]:
    """Run or resume a batch of ``kind`` over the files in ``inputs`` into ``out``."""
    parallel = parallel or 2 * max(1, farm.pool.size)
    if kind == "eval":
        from matfarm.jobs.evaluate import evaluate
        dataset = inputs / MANIFEST if (inputs / MANIFEST).is_file() else inputs
        return await evaluate(dataset, spec, farm, out, progress, parallel)
    if kind == "library":
        from matfarm.jobs.asset_library import build_library
        return await build_library([inputs], spec, farm, out, progress, parallel=parallel)
    if kind == "augment":
        from matfarm.jobs.augment import augment
        return await augment([inputs], spec, farm, out, progress, parallel=parallel)
    raise InputError(f"kind must be one of {', '.join(KINDS)}")


def failed_items(summary: dict[str, Any]) -> tuple[int, int]:
    """(failed, total) items of a batch summary (every kind's summary has both counts)."""
    return int(summary["failed"]), int(summary["total"])

# SPDX-License-Identifier: GPL-3.0-or-later
"""What the API takes and shows: the request bodies, their decoding and checks, and the view
of a job or batch that every route answers with."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import msgspec

from matfarm.api.batches import output_names
from matfarm.api.errors import ApiError
from matfarm.api.runner import artifact_names
from matfarm.jobs.models import JobSpec
from matfarm.jobs.store import JobRecord

if TYPE_CHECKING:
    from matfarm.api.deps import Context

MAX_SPEC_BYTES = 16384


class SpecIn(JobSpec, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """A job spec as the API takes it (JobSpec plus the queue priority)."""

    priority: str = "normal"


class AutoscaleIn(msgspec.Struct, kw_only=True, forbid_unknown_fields=True):
    """``PUT /v1/cluster/autoscale``: a pool's bounds (and, optionally, its pace)."""

    pool: str = "render"
    min: int
    max: int
    enabled: bool = True
    up_cooldown_s: float | None = None
    down_cooldown_s: float | None = None
    idle_s: float | None = None
    target_wait_s: float | None = None


def decode(raw: bytes, kind: Any) -> Any:
    """JSON of ``kind``; nesting too deep for the decoder is a DecodeError like bad JSON."""
    try:
        return msgspec.json.decode(raw, type=kind)
    except RecursionError as err:
        raise msgspec.DecodeError("nested too deeply") from err


def unknown_field(raw: Any, value: Any, where: str = "") -> str | None:
    """The first field of ``raw`` (decoded JSON) that ``value`` (the struct it was converted
    to) has no place for, as a dotted path; None when every field has one."""
    pairs: list[tuple[str, Any, Any]] = []
    if isinstance(value, msgspec.Struct) and isinstance(raw, dict):
        for key, sub in raw.items():
            if key not in value.__struct_fields__:
                return f"{where}{key}"
            pairs.append((f"{where}{key}.", sub, getattr(value, key)))
    elif isinstance(value, list | tuple) and isinstance(raw, list):
        pairs = [(f"{where}{i}.", r, v) for i, (r, v) in enumerate(zip(raw, value, strict=False))]
    for path, sub_raw, sub_value in pairs:
        found = unknown_field(sub_raw, sub_value, path)
        if found is not None:
            return found
    return None


def check_seed(spec: Any) -> None:
    """A spec's seed is one numpy and torch take (0 .. 2**63 - 1): a 422 otherwise."""
    seed = getattr(spec, "seed", 0)
    if isinstance(seed, int) and not 0 <= seed < 2**63:
        raise ApiError(422, "invalid_spec", "seed must be 0 .. 2**63 - 1")


def page_cursor(cursor: float | None) -> float | None:
    """A page cursor (a creation time): finite, or a 422."""
    if cursor is not None and not math.isfinite(cursor):
        raise ApiError(422, "invalid", "cursor must be a finite number (a next_cursor)")
    return cursor


def job_view(rec: JobRecord, c: Context) -> dict[str, Any]:
    """A job or batch as the API shows it: its record (less the stored image's name) with
    its downloads (a job's artifacts, a batch's outputs)."""
    out = msgspec.to_builtins(rec)
    out.pop("image", None)
    folder = c.store.folder(rec.id)
    if rec.kind == "run":
        out["artifacts"] = artifact_names(folder) if folder.is_dir() else []
    else:
        out["outputs"] = output_names(folder / "output",
                                      c.settings.batch_limits.max_outputs_listed)
    return out

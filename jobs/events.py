# SPDX-License-Identifier: GPL-3.0-or-later
"""Progress events: one tagged union, the contract between the stages that report progress
(the pipeline, the batches, the runner) and those that show it (the CLI's bars, the runner's
job snapshot, the SSE stream ``GET /v1/jobs/{id}/events`` and the web UI).

On the wire an event is its tag (``stage``: the SSE event name) and its fields as a JSON
object, ``v`` (:data:`SCHEMA_VERSION`) among them; docs/api.md ("Events") lists the
vocabulary. A reader reads fields by name and ignores fields it does not know, so fields may
be added without a new version; a field removed or changed in meaning is a new version.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import msgspec

SCHEMA_VERSION = 1
"""The version of the event fields (``v`` of every event)."""


class Event(msgspec.Struct, tag_field="stage", kw_only=True):
    """A progress event (abstract)."""

    v: int = SCHEMA_VERSION

    @property
    def stage(self) -> str:
        """The event's tag: its name on the wire."""
        return type(self).__struct_config__.tag

    def fields(self) -> dict[str, Any]:
        """The event's fields as JSON-ready values (the SSE data; ``stage`` left out)."""
        out = msgspec.to_builtins(self)
        out.pop("stage", None)
        return out


class JobState(Event, tag="state"):
    """The job's state changed (``queued``, ``running``, ``done``, ``failed``...)."""

    state: str
    error: str | None = None


class Resumed(Event, tag="resume"):
    """A runner took the job over after another one stopped."""

    runner: str
    renders_kept: int


class LibraryIndex(Event, tag="library"):
    """The library sampler's index of rendered materials (``state``: ``start``)."""

    state: str


class ColourFit(Event, tag="colour_fit"):
    """Colour fitting of the library materials to the photo (``state``: ``start``)."""

    state: str


class SamplerStart(Event, tag="sampler"):
    """The sampler is starting (``state``: ``start``)."""

    state: str
    sampler: str


class Sampling(Event, tag="sampling"):
    """A candidate was rendered and judged."""

    tried: int
    """Candidates rendered so far."""
    valid: int
    """Valid ones among them."""
    n: int
    """Candidates counted (the first ``n`` in order up to the K-th valid)."""
    k: int
    """Valid ones among the counted."""
    k_target: int
    n_max: int
    candidate: dict[str, Any]
    """This candidate's record (docs/result-schema.md, ``candidates[]``)."""


class Mcmc(Event, tag="mcmc"):
    """An MCMC step ended."""

    done: int
    """Full-quality renders spent."""
    total: int
    """The budget of full renders (``mcmc_iters``)."""
    considered: int
    """Proposals considered (``fast``: cheap-screened ones included)."""
    best_loss: float
    start_loss: float
    proposals: list[dict[str, Any]]
    """This step's proposals (docs/result-schema.md, ``mcmc[]``)."""


class Budget(Event, tag="budget"):
    """A render-time budget is used up (``jobs.budget``)."""

    used_s: float
    budget_s: float
    scope: str = "job"
    """``job`` (one pipeline run) or ``batch`` (the batch as a whole)."""


class Batch(Event, tag="batch"):
    """A batch (``kind``: ``eval``, ``library``, ``augment``) started, or one of its items
    started, ended or was skipped."""

    kind: str
    total: int
    done: int
    failed: int
    resumed: int
    skipped: int
    item: str | None = None
    """The item; ``None`` for the batch's first event."""
    state: str | None = None
    """``start``, ``done``, ``failed`` or ``skipped``; ``None`` with ``item``."""
    error: str | None = None


AnyEvent = (JobState | Resumed | LibraryIndex | ColourFit | SamplerStart | Sampling | Mcmc
            | Budget | Batch)
"""Every event kind (decode with ``msgspec.convert({"stage": ..., **fields}, AnyEvent)``)."""

Progress = Callable[[Event], None]
"""Where a stage reports its progress."""


def quiet(event: Event) -> None:
    """A :data:`Progress` that drops every event."""


def decode(stage: str, fields: dict[str, Any]) -> Event:
    """The event of a stored ``(stage, fields)`` pair.

    Raises:
        msgspec.ValidationError: Not an event of this vocabulary.
    """
    return msgspec.convert({**fields, "stage": stage}, AnyEvent)

# SPDX-License-Identifier: GPL-3.0-or-later
"""The sampler interface: an async, cancellable stream of candidate programs for an image."""

from __future__ import annotations

from collections.abc import AsyncIterator
from typing import Protocol

import msgspec

SCHEMA_VERSION = 1


class SampleRequest(msgspec.Struct, frozen=True, kw_only=True):
    """What a sampler is asked for."""

    schema_version: int = SCHEMA_VERSION
    image_jpeg: bytes
    """The input, already brought to 512x512 (JPEG bytes)."""
    n: int
    """At most this many candidates (the job's N)."""
    seed: int = 0
    """Candidate i depends only on (seed, i) and the image, never on timing."""
    start: int = 0
    """First index to produce (a stream resumed on another replica starts where it stopped)."""


class Candidate(msgspec.Struct, frozen=True, kw_only=True):
    """One candidate program."""

    schema_version: int = SCHEMA_VERSION
    index: int
    """Position in the sample order (0-based): accounting follows it."""
    source: str
    """The program text (untrusted: it runs only through the sandbox)."""
    origin: str
    """Where it came from, e.g. ``library:wood/oak_floor_planks`` or ``aug:...#seed``."""
    rejected: str | None = None
    """Set when the sampler's own checks refused the output (it still counts as tried)."""
    error_kind: str | None = None
    """The rejection's kind (``syntax`` or ``policy``, as the render contract names them)."""
    response: str | None = None
    """A model's raw response, when the program was extracted from one."""


class Sampler(Protocol):
    """Streams candidates; closing the iterator (or cancelling its task) stops the work."""

    name: str

    def stream(self, request: SampleRequest) -> AsyncIterator[Candidate]:
        """Candidates 0, 1, ... up to ``request.n``, as they are produced."""
        ...

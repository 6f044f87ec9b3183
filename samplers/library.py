# SPDX-License-Identifier: GPL-3.0-or-later
"""The embedded ``library`` sampler: nearest library materials plus augmentation variants.

The paper's nearest-neighbour baseline with parameter augmentation, for machines with no model.
It needs a :class:`LibraryIndex`: every shipped material's graph and a render, with its loss
against the input under the job's selection metric (``jobs.library_index`` builds it on the
render pool, cached by content hash). Candidates, in order: the ``top`` best matches, then
augmentation-mode variants of them in turn (variant i of material j drawn with the generator
seeded ``(seed, i)``), written as ``named`` programs. Where the job fitted the best matches'
colours to the input (``jobs.colour_fit``), the entries carry the fitted graphs, their origin
reads ``library:<key>+colour``, and variants leave the fitted colours as they are.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator
from dataclasses import dataclass

import numpy as np

from matfarm.materials.graph import MaterialGraph
from matfarm.materials.mutate import AUG, mutate
from matfarm.materials.transpile import to_named
from matfarm.samplers.base import Candidate, SampleRequest


@dataclass(frozen=True)
class IndexEntry:
    """One library material as the sampler sees it."""

    key: str
    source: str
    graph: MaterialGraph
    loss: float
    """Selection-metric loss of its render against this job's input (lower is closer)."""
    fitted: tuple[str, ...] = ()
    """Colour parameters fitted to the input (``jobs.colour_fit``): ``source`` and ``graph``
    carry the fitted colours, and variants keep them."""

    @property
    def label(self) -> str:
        """Its key, with ``+colour`` when its colours were fitted."""
        return f"{self.key}+colour" if self.fitted else self.key


@dataclass(frozen=True)
class LibraryIndex:
    """Library materials ranked for one input (best first)."""

    metric: str
    entries: tuple[IndexEntry, ...]


class LibrarySampler:
    """See the module docstring."""

    name = "library"

    def __init__(self, index: LibraryIndex, top: int = 5) -> None:
        if not index.entries:
            raise ValueError("the library index is empty")
        self.index = index
        self.top = max(1, min(top, len(index.entries)))

    def candidate(self, i: int, seed: int) -> Candidate:
        """Candidate ``i`` (deterministic in ``seed`` and ``i``)."""
        best = self.index.entries[:self.top]
        if i < self.top:
            entry = best[i]
            return Candidate(index=i, source=entry.source, origin=f"library:{entry.label}")
        entry = best[(i - self.top) % self.top]
        m = mutate(entry.graph, np.random.default_rng([seed, i]), AUG, keep=entry.fitted)
        return Candidate(index=i, source=to_named(m.graph),
                         origin=f"aug:{entry.label}#{seed}.{i}")

    async def stream(self, request: SampleRequest) -> AsyncIterator[Candidate]:
        """Candidates 0..n-1; each variant is computed when asked for."""
        for i in range(request.start, request.n):
            yield self.candidate(i, request.seed)
            await asyncio.sleep(0)

# SPDX-License-Identifier: GPL-3.0-or-later
"""The embedded ``library`` sampler: nearest library materials plus augmentation variants.

The paper's nearest-neighbour baseline with parameter augmentation, for machines with no model.
It needs a :class:`LibraryIndex`: every shipped material's graph and a render, with its loss
against the input under the job's selection metric (``jobs.library_index`` builds it on the
render pool, cached by content hash). Candidates, in order: the ``top`` best matches, then
augmentation-mode variants of them in turn (``aug-relevant``: augmentation's rates on the
parameters that can change the render, so no variant renders as its material; variant i of
material j drawn with the generator seeded ``(seed, i)``), written as ``named`` programs.
Where the job fitted the best matches' colours to the input (``jobs.colour_fit``), the
entries carry the fitted graphs, their origin reads ``library:<key>+colour``, and variants
leave the fitted colours as they are. Every ``cross_every``-th variant (default 3; 0: none)
is a structural one instead (``materials.crossover``): the material recombined with another
of the best, its origin ``cross:<a>+<b>#<seed>.<i>``; where no operation applies to the pair,
it is an augmentation variant as usual.
"""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator
from dataclasses import dataclass

import numpy as np

from matfarm.materials.crossover import cross
from matfarm.materials.graph import MaterialGraph
from matfarm.materials.mutate import AUG_RELEVANT, mutate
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

    def __init__(self, index: LibraryIndex, top: int = 5, cross_every: int = 3) -> None:
        if not index.entries:
            raise ValueError("the library index is empty")
        if cross_every < 0:
            raise ValueError("cross_every must be 0 (no crosses) or more")
        self.index = index
        self.top = max(1, min(top, len(index.entries)))
        self.cross_every = cross_every

    def candidate(self, i: int, seed: int) -> Candidate:
        """Candidate ``i`` (deterministic in ``seed`` and ``i``)."""
        best = self.index.entries[:self.top]
        if i < self.top:
            entry = best[i]
            return Candidate(index=i, source=entry.source, origin=f"library:{entry.label}")
        j = i - self.top
        entry = best[j % self.top]
        rng = np.random.default_rng([seed, i])
        if self.cross_every and self.top > 1 and j % self.cross_every == self.cross_every - 1:
            made = self._cross(entry, best, rng, seed, i)
            if made is not None:
                return made
        m = mutate(entry.graph, rng, AUG_RELEVANT, keep=entry.fitted)
        return Candidate(index=i, source=to_named(m.graph),
                         origin=f"aug:{entry.label}#{seed}.{i}")

    @staticmethod
    def _cross(entry: IndexEntry, best: tuple[IndexEntry, ...], rng: np.random.Generator,
               seed: int, i: int) -> Candidate | None:
        """``entry`` recombined with another of the best (None: no operation applies)."""
        others = [e for e in best if e.key != entry.key]
        partner = others[int(rng.integers(len(others)))]
        made = cross(entry.graph, partner.graph, rng)
        if made is None:
            return None
        return Candidate(index=i, source=to_named(made.graph),
                         origin=f"cross:{entry.label}+{partner.key}#{seed}.{i}")

    async def stream(self, request: SampleRequest) -> AsyncIterator[Candidate]:
        """Candidates 0..n-1; each variant is computed when asked for."""
        for i in range(request.start, request.n):
            yield self.candidate(i, request.seed)
            await asyncio.sleep(0)

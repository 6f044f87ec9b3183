# SPDX-License-Identifier: GPL-3.0-or-later
"""MCMC refinement of the selected material: the paper's Algorithm 1 and a faster scheme.

Both run C chains with B proposals per chain per step (``mcmc_chains``, ``mcmc_batch``);
proposal (chain c, step t, slot b) draws from a generator seeded (seed, c, t, b) and each
chain's acceptance coin from its own generator, so the result depends on the seed only, not on
which worker finished first. ``mcmc_iters`` is the number of full-quality renders MCMC may
spend, in both schemes.

``paper`` (the default): Algorithm 1 with the paper's proposals exactly (REFERENCE
4.6; C = B = 1 is the paper): every proposal is rendered at full quality, the best of a
chain's batch is accepted when its loss is below the chain's or when the coin ``u < p_acc``.

``fast`` (``--mcmc-scheme fast``; not the default: on the one photo measured it did not reach
the paper's final loss, BENCHMARKS.md "MCMC schemes"):

1. *Proposals that matter* (``materials.mutate.MCMC_FAST``): only parameters that can change
   the render are drawn (``materials.relevance``), steps are scaled to the parameter's range,
   and a draw that changes nothing is drawn again.
2. *Delayed acceptance*: the chain's coin ``u`` is drawn first; every proposal is rendered
   cheaply (``CHEAP_RESOLUTION`` px, ``CHEAP_SAMPLES`` samples) and scored against the input
   reduced to the same size (``AtSize``); a proposal goes on to a full render only when
   its cheap render differs from the chain's current cheap render and either its cheap loss is
   below the current one's or ``u < p_acc`` (then, as in the paper, the step accepts anyway).
   The acceptance test is then the paper's, taken on the full renders: better full loss, or
   ``u < p_acc``. The screen only removes proposals whose cheap render says they are not
   better, so it can reject a proposal the full render would have taken (a cheap/full
   disagreement) but never accept one the full test refuses, and a step whose coin accepts
   anyway is screened only for failures and no-ops (an unchanged render accepted is no move).
   Proposals considered are capped at ``CONSIDER_FACTOR x mcmc_iters``.

Both budgets are reported (``McmcStats``): proposals considered and full renders, with the
cheap renders and how many full renders differed from their chain's current render.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from typing import Any

import msgspec
import numpy as np

from matfarm.actors.pool import RenderPool
from matfarm.jobs import events
from matfarm.jobs.budget import exhausted as budget_spent
from matfarm.jobs.events import Progress
from matfarm.jobs.models import JobSpec, McmcStats, Proposal, Screened
from matfarm.jobs.pipeline import _request
from matfarm.materials.graph import MaterialGraph
from matfarm.materials.mutate import MCMC, MCMC_FAST, MutationError, mutate
from matfarm.materials.transpile import to_named
from matfarm.workers.protocol import RenderResult
from matfarm.workers.settings import RenderSettings

log = logging.getLogger(__name__)
CHEAP_RESOLUTION = 128
CHEAP_SAMPLES = 2
CONSIDER_FACTOR = 10
"""``fast``: proposals considered per full render the budget allows, at most."""


@dataclass
class Chain:
    """One MCMC chain's state."""

    graph: MaterialGraph
    loss: float
    accept_rng: np.random.Generator
    jpeg: bytes = b""
    """Its current full render (``b""``: not known)."""
    cheap_jpeg: bytes = b""
    cheap_loss: float = math.inf


@dataclass
class Refinement:
    """What MCMC produced."""

    proposals: list[Proposal] = field(default_factory=list)
    screened: list[Screened] = field(default_factory=list)
    best_graph: MaterialGraph | None = None
    best_loss: float = math.inf
    best_jpeg: bytes = b""
    best_origin: str = ""
    wall_s: float = 0.0
    scheme: str = "paper"
    cheap_renders: int = 0
    start_loss: float = math.inf

    def stats(self) -> McmcStats:
        """The counts ``result.json`` reports."""
        return McmcStats(scheme=self.scheme,
                         considered=len(self.proposals) + len(self.screened),
                         full_renders=len(self.proposals), cheap_renders=self.cheap_renders,
                         render_changed=sum(bool(p.render_changed) for p in self.proposals),
                         accepted=sum(p.accepted for p in self.proposals))


class AtSize:
    """A job's scorer seen at the cheap size: ``losses`` compares against the target reduced
    to ``CHEAP_RESOLUTION`` px (``actors.scorer``), so both sides of the cheap comparison lose
    the same detail and no second scorer is placed."""

    def __init__(self, scorer: Any, size: int = CHEAP_RESOLUTION) -> None:
        self.scorer, self.size = scorer, size
        self.name = scorer.name

    async def losses(self, jpegs: list[bytes]) -> list[float]:
        """Losses of cheap renders against the reduced target."""
        return await self.scorer.losses(jpegs, size=self.size)


def cheap_settings(settings: RenderSettings) -> RenderSettings:
    """The cheap render of the ``fast`` scheme's screen (never above the job's own)."""
    return settings.replace(resolution=min(CHEAP_RESOLUTION, settings.resolution),
                            samples=min(CHEAP_SAMPLES, settings.samples))


async def mcmc_stage(spec: JobSpec, graph: MaterialGraph, loss: float, jpeg: bytes,
                     pool: RenderPool, scorer: Any, settings: RenderSettings,
                     progress: Progress = events.quiet, cheap_scorer: Any = None) -> Refinement:
    """Refine ``graph`` (loss ``loss``, full render ``jpeg``) with at most ``spec.mcmc_iters``
    full renders, by ``spec.mcmc_scheme``. ``cheap_scorer`` scores the ``fast`` scheme's cheap
    renders (``AtSize(scorer)`` in a job; ``None``: ``scorer`` itself)."""
    start = time.monotonic()
    out = Refinement(best_graph=graph, best_loss=loss, best_jpeg=jpeg, best_origin="start",
                     scheme=spec.mcmc_scheme, start_loss=loss)
    chains = [Chain(graph, loss, np.random.default_rng([spec.seed, 2, c]), jpeg)
              for c in range(spec.mcmc_chains)]
    try:
        if spec.mcmc_scheme == "fast":
            await _fast(spec, chains, out, pool, scorer, cheap_scorer or scorer, settings,
                        progress)
        else:
            await _paper(spec, chains, out, pool, scorer, settings, progress)
    except MutationError as err:
        log.warning("MCMC stopped: %s", err)
    out.wall_s = time.monotonic() - start
    return out


def _stopped(pool: RenderPool, out: Refinement) -> bool:
    if budget_spent(pool):
        log.info("MCMC stopped after %d proposals: the job's render budget is used up",
                 len(out.proposals))
        return True
    return False


async def _gather(pool: RenderPool, count: int) -> dict[int, RenderResult]:
    results: dict[int, RenderResult] = {}
    for _ in range(count):
        (_, index), res = await pool.next()
        results[index] = res
    return results


async def _paper(spec: JobSpec, chains: list[Chain], out: Refinement, pool: RenderPool,
                 scorer: Any, settings: RenderSettings, progress: Progress) -> None:
    c_n, b_n, budget = spec.mcmc_chains, spec.mcmc_batch, spec.mcmc_iters
    for t in range(math.ceil(budget / (c_n * b_n)) if budget else 0):
        if _stopped(pool, out):
            return
        batch: dict[int, tuple[int, int, MaterialGraph, list[str]]] = {}
        for c, chain in enumerate(chains):
            for b in range(b_n):
                index = (t * c_n + c) * b_n + b
                if index >= budget:
                    continue
                m = mutate(chain.graph, np.random.default_rng([spec.seed, 1, c, t, b]), MCMC)
                batch[index] = (c, b, m.graph, m.changed)
                pool.submit(("mcmc", index), _request(to_named(m.graph), settings,
                                                      f"proposal {index}"))
        results = await _gather(pool, len(batch))
        valid = [i for i in sorted(batch) if results[i].valid]
        losses = dict(zip(valid, await scorer.losses([results[i].jpeg for i in valid]),
                          strict=True))
        first = len(out.proposals)
        coins = {c: chain.accept_rng.uniform() for c, chain in enumerate(chains)
                 if any(batch[i][0] == c for i in batch)}
        _step(out, chains, t, batch, results, losses, spec.p_acc, coins)
        _report(progress, out, budget, first)


def _report(progress: Progress, out: Refinement, budget: int, first: int) -> None:
    progress(events.Mcmc(done=len(out.proposals), total=budget,
                         considered=len(out.proposals) + len(out.screened),
                         best_loss=out.best_loss, start_loss=out.start_loss,
                         proposals=msgspec.to_builtins(out.proposals[first:])))


def _step(out: Refinement, chains: list[Chain], t: int, batch: dict, results: dict,
          losses: dict[int, float], p_acc: float, coins: dict[int, float],
          cheap: dict[int, float] | None = None) -> None:
    """Acceptance test of every chain for step ``t`` on full renders; records the
    proposals."""
    for c, chain in enumerate(chains):
        mine = [i for i in sorted(batch) if batch[i][0] == c]
        if not mine:
            continue
        before = chain.jpeg
        scored = [i for i in mine if i in losses]
        chosen = min(scored, key=lambda i: (losses[i], i)) if scored else None
        accepted = chosen is not None and (losses[chosen] < chain.loss or coins[c] < p_acc)
        if accepted:
            chain.graph, chain.loss = batch[chosen][2], losses[chosen]
            chain.jpeg = results[chosen].jpeg
            if cheap is not None:
                chain.cheap_jpeg, chain.cheap_loss = batch[chosen][4], cheap[chosen]
            if chain.loss < out.best_loss:
                out.best_graph, out.best_loss = chain.graph, chain.loss
                out.best_jpeg, out.best_origin = results[chosen].jpeg, f"mcmc:{chosen}"
        for i in mine:
            res = results[i]
            out.proposals.append(Proposal(
                index=i, chain=c, step=t, slot=batch[i][1], valid=res.valid,
                loss=losses.get(i), changed=batch[i][3], chosen=i == chosen,
                accepted=accepted and i == chosen, current_loss=chain.loss,
                render_s=res.render_s,
                render_changed=(res.jpeg != before) if before and res.valid else None,
                cheap_loss=None if cheap is None else cheap.get(i)))


async def _fast(spec: JobSpec, chains: list[Chain], out: Refinement, pool: RenderPool,
                scorer: Any, cheap_scorer: Any, settings: RenderSettings,
                progress: Progress) -> None:
    cheap = cheap_settings(settings)
    budget = spec.mcmc_iters
    pool.submit(("mcmc-cheap", -1), _request(to_named(chains[0].graph), cheap, "mcmc start"))
    (_, _), res = await pool.next()
    out.cheap_renders += 1
    start = (await cheap_scorer.losses([res.jpeg]))[0] if res.jpeg else math.inf
    for chain in chains:
        chain.cheap_jpeg, chain.cheap_loss = res.jpeg, start
    t = considered = 0
    while budget and len(out.proposals) < budget and considered < CONSIDER_FACTOR * budget:
        if _stopped(pool, out):
            return
        coins = {c: chain.accept_rng.uniform() for c, chain in enumerate(chains)}
        batch: dict[int, tuple] = {}
        for c, chain in enumerate(chains):
            for b in range(spec.mcmc_batch):
                m = mutate(chain.graph, np.random.default_rng([spec.seed, 1, c, t, b]),
                           MCMC_FAST)
                batch[considered] = (c, b, m.graph, m.changed)
                pool.submit(("mcmc-cheap", considered), _request(
                    to_named(m.graph), cheap, f"proposal {considered} (cheap)"))
                considered += 1
        first = len(out.proposals)
        promoted, cheap_losses = await _screen(out, chains, t, batch, pool, cheap_scorer,
                                               spec.p_acc, coins, budget)
        for i in promoted:
            pool.submit(("mcmc", i), _request(to_named(batch[i][2]), settings,
                                              f"proposal {i}"))
        results = await _gather(pool, len(promoted))
        valid = [i for i in promoted if results[i].valid]
        losses = dict(zip(valid, await scorer.losses([results[i].jpeg for i in valid]),
                          strict=True))
        _step(out, chains, t, {i: batch[i] for i in promoted}, results, losses, spec.p_acc,
              coins, cheap_losses)
        _report(progress, out, budget, first)
        t += 1


async def _screen(out: Refinement, chains: list[Chain], t: int, batch: dict,
                  pool: RenderPool, cheap_scorer: Any, p_acc: float, coins: dict[int, float],
                  budget: int) -> tuple[list[int], dict[int, float]]:
    """Cheap-render ``batch``; the proposals that go on to a full render (within the budget)
    and every scored cheap loss. The others are recorded as screened."""
    cheap = await _gather(pool, len(batch))
    out.cheap_renders += len(batch)
    for i, res in cheap.items():
        batch[i] = (*batch[i], res.jpeg)
    fresh = [i for i in sorted(batch) if cheap[i].jpeg
             and cheap[i].jpeg != chains[batch[i][0]].cheap_jpeg]
    losses = dict(zip(fresh, await cheap_scorer.losses([cheap[i].jpeg for i in fresh]),
                      strict=True))
    promoted: list[int] = []
    for i in sorted(batch):
        c, slot, _, changed, jpeg = batch[i]
        chain = chains[c]
        if not jpeg:
            reason = "invalid"
        elif i not in losses:
            reason = "unchanged"
        elif coins[c] >= p_acc and losses[i] >= chain.cheap_loss:
            reason = "worse"
        elif len(out.proposals) + len(promoted) >= budget:
            reason = "budget"
        else:
            promoted.append(i)
            continue
        out.screened.append(Screened(index=i, chain=c, step=t, slot=slot, reason=reason,
                                     cheap_loss=losses.get(i), changed=changed))
    return promoted, losses

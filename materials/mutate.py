# SPDX-License-Identifier: GPL-3.0-or-later
"""Perturbing a material's parameters: VLMaterial's augmentation and MCMC proposal modes.

Every draw comes from the ``numpy.random.Generator`` passed in, in parameter order, so the same
graph, mode and generator state always give the same result (REFERENCE 4.1-4.3, 4.6):

- numbers (floats, ints, vectors element-wise, ramp positions, curve points): uniform within
  ``+-max(|v| * ratio, min_amount)`` of the current value, clipped to the parameter's range;
  integers rounded (``floor(x + 0.5)``);
- colours (RGB as HSV; alpha kept): augmentation redraws the hue uniformly on [0, 1) and moves
  saturation and value by up to +-``color_ratio``; MCMC moves hue, saturation and value by up to
  +-``color_ratio`` (hue wrapped), so a proposal is a step, not a new colour;
- enums and booleans: a uniformly drawn candidate is adopted with probability
  ``discrete_prob``;
- gate: a parameter at its default is drawn only with probability ``default_prob``
  (augmentation 0.2), others with ``perturb_prob`` (1.0);
- MCMC perturbs a subset: ``max(round(0.1 * M), 2)`` of the M mutable parameters, drawn
  without replacement each step (:func:`mcmc_subset`).

Alpha is kept: VLMaterial perturbs it too, but a program's colours are opaque and an alpha
change only shows where a shader reads it (Principled ``Alpha`` is its own parameter).
"""

from __future__ import annotations

import colorsys
import math
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from matfarm.errors import InputError
from matfarm.materials import relevance
from matfarm.materials.graph import MaterialGraph
from matfarm.materials.params import Param, apply, parameter_space, same_value

TOKEN_BUDGET = 2048


@dataclass(frozen=True)
class MutationMode:
    """Rates of one perturbation mode."""

    name: str
    ratio: float
    """Half-width of a numeric step, relative to the value."""
    color_ratio: float
    """Half-width of a saturation/value (and, in MCMC, hue) step."""
    min_amount: float
    """Smallest numeric half-width."""
    discrete_prob: float
    """Probability of adopting a redrawn enum/boolean."""
    default_prob: float
    """Probability of drawing a parameter that is at its default."""
    perturb_prob: float = 1.0
    """Probability of drawing a parameter that is off its default."""
    random_hue: bool = False
    """Redraw the hue uniformly (augmentation) instead of stepping it (MCMC)."""
    token_budget: int | None = None
    """Longest program, in tokens, the mode may produce (augmentation: the training budget)."""
    subset_fraction: float | None = None
    """Fraction of the mutable parameters perturbed per step (MCMC)."""
    subset_min: int = 2
    relevant_only: bool = False
    """Draw only parameters that can change the render (``materials.relevance``), steps
    scaled to the parameter's range, and redraw a proposal that changes nothing."""


AUG = MutationMode("aug", ratio=0.25, color_ratio=0.5, min_amount=0.05, discrete_prob=0.25,
                   default_prob=0.2, random_hue=True, token_budget=TOKEN_BUDGET)
MCMC = MutationMode("mcmc", ratio=0.2, color_ratio=0.2, min_amount=0.05, discrete_prob=0.2,
                    default_prob=1.0, subset_fraction=0.1)
MCMC_FAST = MutationMode("mcmc-fast", ratio=0.2, color_ratio=0.2, min_amount=0.05,
                         discrete_prob=0.2, default_prob=1.0, subset_fraction=0.1,
                         relevant_only=True)
AUG_RELEVANT = MutationMode("aug-relevant", ratio=0.25, color_ratio=0.5, min_amount=0.05,
                            discrete_prob=0.25, default_prob=0.2, random_hue=True,
                            token_budget=TOKEN_BUDGET, relevant_only=True)
MODES = {"aug": AUG, "mcmc": MCMC, "mcmc-fast": MCMC_FAST, "aug-relevant": AUG_RELEVANT}
SMALL_SPAN = 20.0
"""Ranges at most this wide get steps of at least ``SMALL_STEP`` of their width
(relevant-only modes)."""
SMALL_STEP = 0.05
REDRAWS = 8
"""Relevant-only modes: draws tried before a proposal that changes nothing is given up."""


class MutationError(InputError):
    """A mutation that cannot be made (no parameters, or no way to fit the token budget)."""


@dataclass
class Mutation:
    """One perturbed graph."""

    graph: MaterialGraph
    drawn: list[str] = field(default_factory=list)
    """Parameters that went through a draw."""
    changed: list[str] = field(default_factory=list)
    """Parameters whose value differs afterwards."""
    reset: list[str] = field(default_factory=list)
    """Parameters put back to their defaults to fit the token budget."""


def _width(value: float, lo: float, hi: float, mode: MutationMode, integer: bool) -> float:
    """Half-width of a numeric step. Relevant-only modes scale it to the range too: at least
    ``SMALL_STEP`` of a narrow range, at most a quarter of a bounded one, and at least 1 for
    an integer (a smaller step rounds back to the same value)."""
    w = max(abs(value) * mode.ratio, mode.min_amount)
    if not mode.relevant_only:
        return w
    span = hi - lo
    if 0.0 < span <= SMALL_SPAN:
        w = max(w, SMALL_STEP * span)
    if math.isfinite(span) and span > 0.0:
        w = min(w, 0.25 * span)
    return max(w, 1.0) if integer else w


def _numeric(rng: np.random.Generator, value: float, lo: float, hi: float,
             mode: MutationMode, integer: bool = False) -> float:
    w = _width(value, lo, hi, mode, integer)
    return float(min(max(rng.uniform(value - w, value + w), lo), hi))


def _end(value: float, lo: float, hi: float, mode: MutationMode, sign: int) -> float:
    """The end of ``value``'s reach under ``mode`` on the ``sign`` side, in its range."""
    w = max(abs(value) * mode.ratio, mode.min_amount)
    return float(min(max(value + sign * w, lo), hi))


ENDS = ("low", "high")
_END_TYPES = ("float", "int", "vector")


def at_end(graph: MaterialGraph, end: str, mode: MutationMode = AUG) -> MaterialGraph:
    """``graph`` with every mutable number (floats, integers, vectors element-wise) at the
    ``low`` or ``high`` end of what ``mode`` can draw for it: ``value -+ max(|value| *
    ratio, min_amount)``, within its range, integers rounded. Colours, enums, booleans and
    curve points are kept. The library is checked valid at both ends
    (``materials/data/verify_library.py``)."""
    if end not in ENDS:
        raise ValueError(f"end must be one of {ENDS}, got {end!r}")
    sign = -1 if end == "low" else 1
    values: dict[str, Any] = {}
    for p in mutable(graph):
        if p.type not in _END_TYPES:
            continue
        lo, hi = p.range if p.range is not None else (-math.inf, math.inf)
        if p.type == "vector":
            values[p.id] = [_end(float(v), lo, hi, mode, sign) for v in p.value]
        elif p.type == "int":
            x = _end(float(p.value), lo, hi, mode, sign)
            values[p.id] = int(min(max(math.floor(x + 0.5), lo), hi))
        else:
            values[p.id] = _end(float(p.value), lo, hi, mode, sign)
    return apply(graph, values)


def _color(rng: np.random.Generator, value: list[float], mode: MutationMode) -> list[float]:
    h, s, v = colorsys.rgb_to_hsv(*(min(max(c, 0.0), 1.0) for c in value[:3]))
    cr = mode.color_ratio
    h = rng.uniform(0.0, 1.0) if mode.random_hue else (h + rng.uniform(-cr, cr)) % 1.0
    s = min(max(rng.uniform(s - cr, s + cr), 0.0), 1.0)
    v = min(max(rng.uniform(v - cr, v + cr), 0.0), 1.0)
    rgb = [min(max(c, 0.0), 1.0) for c in colorsys.hsv_to_rgb(h, s, v)]
    return rgb + list(value[3:])


def draw(param: Param, rng: np.random.Generator, mode: MutationMode,
         bounds: tuple[float, float] | None = None) -> Any:
    """A new value for ``param`` (possibly the same one, for discrete draws), within
    ``bounds`` when given (else the parameter's range)."""
    value = param.value
    if param.type in ("enum", "bool"):
        choices = list(param.items) if param.type == "enum" else [False, True]
        pick = choices[int(rng.integers(len(choices)))]
        return pick if rng.uniform() < mode.discrete_prob else value
    if param.type == "color":
        return _color(rng, value, mode)
    rng_range = bounds or param.range
    lo, hi = rng_range if rng_range is not None else (-math.inf, math.inf)
    if param.type in ("vector", "point"):
        return [_numeric(rng, float(v), lo, hi, mode) for v in value]
    if param.type == "int":
        x = _numeric(rng, float(value), lo, hi, mode, integer=True)
        return int(min(max(math.floor(x + 0.5), lo), hi))
    return _numeric(rng, float(value), lo, hi, mode)


def mutable(graph: MaterialGraph, mode: MutationMode | None = None) -> list[Param]:
    """The parameters a mutation may touch (in a relevant-only mode: those that can change
    the render)."""
    if mode is not None and mode.relevant_only:
        return relevance.relevant(graph)
    return [p for p in parameter_space(graph) if p.mutable]


def mcmc_subset(graph: MaterialGraph, rng: np.random.Generator,
                mode: MutationMode = MCMC) -> list[str]:
    """One step's parameter ids: ``max(round(fraction * M), min)`` of M, without replacement."""
    ids = [p.id for p in mutable(graph, mode)]
    if not ids:
        raise MutationError("the material has no mutable parameters")
    k = max(int((mode.subset_fraction or 0.1) * len(ids) + 0.5), mode.subset_min)
    k = min(k, len(ids))
    picked = rng.choice(len(ids), size=k, replace=False)
    return [ids[i] for i in sorted(int(i) for i in picked)]


def mutate(graph: MaterialGraph, rng: np.random.Generator, mode: MutationMode | str = AUG,
           only: Sequence[str] | None = None,
           fits: Callable[[MaterialGraph], bool] | None = None,
           keep: Collection[str] = ()) -> Mutation:
    """Perturb ``graph``'s parameters (all, or the ids in ``only``), never those in ``keep``
    (a library material's fitted colours, ``jobs.colour_fit``).

    MCMC mode without ``only`` draws its own subset first (:func:`mcmc_subset`). ``fits`` (for
    modes with a token budget) says whether a graph's program is short enough; parameters are
    reset to their defaults, in a random order, until it is.
    """
    mode = MODES[mode] if isinstance(mode, str) else mode
    for _ in range(REDRAWS if mode.relevant_only else 1):
        out = _mutate_once(graph, rng, mode, only, keep)
        if out.changed:
            break
    if fits is not None and not fits(out.graph):
        _fit(out, graph, rng, fits)
    return out


def _mutate_once(graph: MaterialGraph, rng: np.random.Generator, mode: MutationMode,
                 only: Sequence[str] | None, keep: Collection[str]) -> Mutation:
    if only is None and mode.subset_fraction is not None:
        only = mcmc_subset(graph, rng, mode)
    wanted = None if only is None else set(only)
    types = relevance.node_types(graph) if mode.relevant_only else {}
    values, drawn, changed = {}, [], []
    for p in mutable(graph, mode):
        if (wanted is not None and p.id not in wanted) or p.id in keep:
            continue
        if wanted is None:
            gate = mode.default_prob if p.at_default else mode.perturb_prob
            if rng.uniform() >= gate:
                continue
        bounds = relevance.valid_range(types[p.node], p) if mode.relevant_only else None
        new = draw(p, rng, mode, bounds)
        drawn.append(p.id)
        if not same_value(new, p.value):
            values[p.id] = new
            changed.append(p.id)
    return Mutation(apply(graph, values), drawn, changed)


def _fit(out: Mutation, original: MaterialGraph, rng: np.random.Generator,
         fits: Callable[[MaterialGraph], bool]) -> None:
    """Reset parameters (off their defaults, with a default) until ``fits`` says yes."""
    candidates = [p for p in parameter_space(out.graph)
                  if p.default is not None and not p.at_default
                  and p.kind in ("input", "output", "attr", "ramp")]
    order = [candidates[int(i)] for i in rng.permutation(len(candidates))]
    graph = out.graph
    for p in order:
        graph = apply(graph, {p.id: p.default})
        out.reset.append(p.id)
        if fits(graph):
            out.graph = graph
            out.changed = [c for c in out.changed if c not in out.reset]
            return
    raise MutationError(f"the program does not fit the {TOKEN_BUDGET}-token budget even"
                        " with every parameter at its default")

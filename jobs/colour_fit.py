# SPDX-License-Identifier: GPL-3.0-or-later
"""Colour fitting: move a material's palette to the photo's colours in a few cheap renders.

A material's colours (``materials.recolour.colour_params``) are moved together by one
:class:`~matfarm.materials.recolour.PaletteShift`: a gain per linear-RGB channel and a
lightness contrast. The photo and each render are summarised (:func:`colour_stats`) over a
64 px version of the image, outside the centred flash-highlight disk that the ``appearance``
metric also leaves out: the mean linear RGB, the mean CIELAB colour and the spread (standard
deviation) of L*.

Each shift component is solved on its own by the secant method: the log of a channel's
mean moves with that channel's log gain (slope 1 for a purely diffuse render, less where the
light's reflection adds a constant), the log of the L* spread with the log contrast. The
first step assumes slope 1; every later step uses the slope measured between the last two
renders where it lies in [0.2, 3] (else the last one), and no step moves a component by more
than :data:`MAX_STEP`. The material as it is, then :data:`STEPS` steps: 1 + STEPS
renders per material, all at :data:`FIT_SETTINGS` (a small fraction of a full render). The
materials of one job are fitted at once on the job's render pool, each round's renders in
parallel. The render closest to the photo (:func:`fit_error`) wins, the material as it was
included, so a fit never moves a material away from the photo. Deterministic: no random
draws, the render seed fixed by the preset.

``mean CIELAB distance`` (reported as ``lab_distance``) is the Euclidean distance between
the mean Lab colour of the photo and of the render (CIE76 Delta E of the means).
"""

from __future__ import annotations

import io
import uuid
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from PIL import Image

from matfarm.actors.pool import RenderPool
from matfarm.errors import InputError
from matfarm.jobs.budget import exhausted as budget_spent
from matfarm.jobs.models import FitRecord
from matfarm.materials.graph import MaterialGraph
from matfarm.materials.recolour import PaletteShift, colour_params, linear_to_lab, recolour
from matfarm.materials.transpile import to_named
from matfarm.samplers.library import LibraryIndex
from matfarm.scoring.config import ScoringConfig
from matfarm.workers.protocol import RenderRequest
from matfarm.workers.settings import RenderSettings

FIT_SETTINGS = RenderSettings(samples=4, resolution=128)
"""Fitting renders: colour statistics need neither detail nor many samples."""
STATS_SIZE = 64
STEPS = 4
LOW = np.array([-4.0, -4.0, -4.0, -1.0])
HIGH = np.array([4.0, 4.0, 4.0, 1.0])
"""Bounds of the shift (log gains, log contrast)."""
SLOPES = (0.2, 3.0)
"""Secant slopes believed; others keep the last one."""
MAX_STEP = 1.5
"""Largest change of a component per step (a factor of e^1.5 = 4.5 in gain)."""
SPREAD_WEIGHT = 0.5
"""Weight of the L* spread difference against the mean colour's in :func:`fit_error`."""
_EPS = 1e-4


@dataclass(frozen=True)
class Stats:
    """Colour statistics of one image (module docstring)."""

    linear: np.ndarray
    """Mean linear RGB."""
    lab: np.ndarray
    """Mean CIELAB colour."""
    spread: float
    """Standard deviation of L*."""

    def coords(self) -> np.ndarray:
        """What the secant steps move: log mean linear RGB and log spread."""
        return np.log(np.array([*self.linear, self.spread]) + _EPS)


@dataclass(frozen=True)
class Fitted:
    """A fitted material: the graph to use and what the fit did."""

    graph: MaterialGraph
    record: FitRecord


def colour_stats(jpeg: bytes, highlight_radius: float | None = None) -> Stats:
    """The :class:`Stats` of an sRGB image."""
    radius = (ScoringConfig().appearance_highlight_radius if highlight_radius is None
              else highlight_radius)
    try:
        with Image.open(io.BytesIO(jpeg)) as im:
            srgb = np.asarray(im.convert("RGB"), dtype=np.float64) / 255.0
    except (OSError, ValueError) as err:
        raise InputError(f"not an image: {err}") from err
    linear = np.where(srgb <= 0.04045, srgb / 12.92, ((srgb + 0.055) / 1.055) ** 2.4)
    small = np.stack([np.asarray(Image.fromarray(linear[..., c].astype(np.float32), mode="F")
                                 .resize((STATS_SIZE, STATS_SIZE), Image.Resampling.BOX))
                      for c in range(3)], axis=-1).astype(np.float64)
    centre = (STATS_SIZE - 1) / 2
    yy, xx = np.mgrid[:STATS_SIZE, :STATS_SIZE]
    keep = np.hypot(yy - centre, xx - centre) >= radius * STATS_SIZE
    pix = small[keep]
    lab = linear_to_lab(pix)
    return Stats(linear=pix.mean(axis=0), lab=lab.mean(axis=0), spread=float(lab[:, 0].std()))


def lab_distance(a: Stats, b: Stats) -> float:
    """Mean CIELAB distance between two images' statistics (module docstring)."""
    return float(np.linalg.norm(a.lab - b.lab))


def fit_error(stats: Stats, target: Stats) -> float:
    """How far a render is from the photo: mean CIELAB distance plus
    :data:`SPREAD_WEIGHT` x the L* spread difference."""
    return lab_distance(stats, target) + SPREAD_WEIGHT * abs(stats.spread - target.spread)


class _Fit:
    """One material's fit in progress."""

    def __init__(self, key: str, graph: MaterialGraph, target: Stats) -> None:
        self.key, self.graph, self.target = key, graph, target
        self.params = colour_params(graph)
        self.tried: list[tuple[np.ndarray, Stats]] = []
        self.slope = np.ones(4)

    def shifted(self, theta: np.ndarray) -> MaterialGraph:
        return recolour(self.graph, self.params, PaletteShift.of(theta))

    def best(self) -> tuple[np.ndarray, Stats]:
        return min(self.tried, key=lambda t: fit_error(t[1], self.target))

    def next_shift(self) -> np.ndarray:
        """A secant step from the last render, per component."""
        theta, stats = self.tried[-1]
        if len(self.tried) > 1:
            prev_theta, prev = self.tried[-2]
            d_theta = theta - prev_theta
            d_y = stats.coords() - prev.coords()
            with np.errstate(divide="ignore", invalid="ignore"):
                measured = d_y / d_theta
            # a slope outside SLOPES (a channel at its floor, or moved by another component)
            # says nothing about this component: the last one stays
            ok = (np.abs(d_theta) > 1e-6) & (measured >= SLOPES[0]) & (measured <= SLOPES[1])
            self.slope[ok] = measured[ok]
        step = np.clip((self.target.coords() - stats.coords()) / self.slope, -MAX_STEP, MAX_STEP)
        return np.clip(theta + step, LOW, HIGH)

    def record(self) -> FitRecord:
        spread = float(self.target.spread)
        if not self.tried:
            return FitRecord(key=self.key, params=[p.id for p in self.params],
                             shift=[0.0] * 4, renders=0, lab_distance_before=None,
                             lab_distance_after=None, spread_before=None, spread_after=None,
                             target_spread=spread)
        before, (theta, after) = self.tried[0][1], self.best()
        return FitRecord(key=self.key, params=[p.id for p in self.params],
                         shift=[float(x) for x in theta], renders=len(self.tried),
                         lab_distance_before=lab_distance(before, self.target),
                         lab_distance_after=lab_distance(after, self.target),
                         spread_before=before.spread, spread_after=after.spread,
                         target_spread=spread)


async def _render_round(pool: RenderPool, graphs: dict[int, MaterialGraph],
                        settings: RenderSettings) -> dict[int, Stats | None]:
    """Render every graph at once; the statistics of each (``None`` where it failed)."""
    for i, graph in graphs.items():
        pool.submit(("colour-fit", i), RenderRequest(
            request_id=uuid.uuid4().hex, source=to_named(graph), name="colour fit",
            settings=settings))
    out: dict[int, Stats | None] = {}
    for _ in range(len(graphs)):
        tag, res = await pool.next()
        out[tag[1]] = colour_stats(res.jpeg) if res.jpeg else None
    return out


async def fit_colours(items: Sequence[tuple[str, MaterialGraph]], photo: bytes,
                      pool: RenderPool, threads: int = 0,
                      settings: RenderSettings = FIT_SETTINGS) -> list[Fitted]:
    """Each ``(key, graph)`` with its colours fitted to ``photo`` (module docstring)."""
    settings = settings.replace(threads=threads)
    target = colour_stats(photo)
    fits = [_Fit(key, graph, target) for key, graph in items]
    shifts = {i: np.zeros(4) for i, f in enumerate(fits) if f.params}
    for _ in range(STEPS + 1):
        if not shifts or budget_spent(pool):
            break
        got = await _render_round(pool, {i: fits[i].shifted(th) for i, th in shifts.items()},
                                  settings)
        for i, theta in list(shifts.items()):
            if got[i] is None:  # a shifted palette that does not render ends the fit
                del shifts[i]
                continue
            fits[i].tried.append((theta, got[i]))
        shifts = {i: fits[i].next_shift() for i in shifts}
    out = []
    for fit in fits:
        theta = fit.best()[0] if fit.tried else np.zeros(4)
        graph = fit.shifted(theta) if theta.any() else fit.graph
        out.append(Fitted(graph, fit.record()))
    return out


async def fit_index(index: LibraryIndex, count: int, photo: bytes, pool: RenderPool,
                    threads: int = 0) -> tuple[LibraryIndex, list[FitRecord]]:
    """``index`` with the colours of its first ``count`` materials (those the sampler will
    try) fitted to ``photo``, and what each fit did."""
    head = index.entries[:count]
    fitted = await fit_colours([(e.key, e.graph) for e in head], photo, pool, threads)
    entries = []
    for entry, fit in zip(head, fitted, strict=True):
        if fit.graph is entry.graph:
            entries.append(entry)
            continue
        entries.append(replace(entry, source=to_named(fit.graph), graph=fit.graph,
                               fitted=tuple(fit.record.params)))
    return (LibraryIndex(metric=index.metric, entries=(*entries, *index.entries[count:])),
            [f.record for f in fitted])

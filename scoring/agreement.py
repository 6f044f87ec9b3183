# SPDX-License-Identifier: GPL-3.0-or-later
"""How well a metric agrees with a person's judgement of which material matches a photo.

A judged set (``tests/data/judged/photos.json``, made by eye) lists, for each photo, the
library materials a person accepts as matching it in colour and kind, and triplets
``(photo, A, B)`` where A is clearly closer than B. A metric ranks every library render
against each photo; its agreement is

* **top-1 / top-3**: the share of photos (with at least one accepted material) whose best /
  three best materials include an accepted one;
* **triplet accuracy**: the share of triplets the metric orders as the person did.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import torch

from matfarm.errors import InputError
from matfarm.scoring.images import to_batch
from matfarm.scoring.metrics import Metric


@dataclass(frozen=True)
class JudgedPhoto:
    """One photo and the materials a person accepted for it."""

    photo: str
    """File stem of the photo."""
    accepted: tuple[str, ...]
    """Library materials (file stems) accepted as matching in colour and kind; may be empty."""
    confidence: str
    """``clear``, or ``weak: ...`` / ``none: ...`` with the person's reason."""


@dataclass(frozen=True)
class JudgedSet:
    """A judged set as read from its JSON file."""

    photos: tuple[JudgedPhoto, ...]
    """Every judged photo."""
    triplets: tuple[tuple[str, str, str], ...]
    """``(photo, closer, farther)`` stems."""
    materials: tuple[str, ...] = ()
    """The library materials (stems) the person looked at; a ranking considers only these
    (materials added to the library later are not judged). Empty: every material scored."""


def load_judged(path: str | Path) -> JudgedSet:
    """Read a judged set (see ``tests/data/judged/README.md`` for the format).

    Raises:
        InputError: Missing file or fields.
    """
    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
        photos = tuple(JudgedPhoto(p["photo"], tuple(p["accepted"]), p["confidence"])
                       for p in doc["photos"])
        triplets = tuple((t[0], t[1], t[2]) for t in doc["triplets"])
        materials = tuple(doc.get("materials", ()))
    except (OSError, ValueError, KeyError, IndexError, TypeError) as err:
        raise InputError(f"{path}: not a judged set ({err})") from err
    return JudgedSet(photos, triplets, materials)


@dataclass(frozen=True)
class PhotoRanking:
    """One photo's ranking under a metric."""

    photo: str
    """File stem."""
    top: tuple[str, ...]
    """The three best materials, best first."""
    hit_rank: int | None
    """1-based rank of the best-ranked accepted material; ``None`` when none is accepted."""


@dataclass(frozen=True)
class Agreement:
    """Agreement of one metric with a judged set."""

    metric: str
    """The metric that ran."""
    photos: tuple[PhotoRanking, ...]
    """Per photo, in judged-set order."""
    triplets_right: int
    """Triplets ordered as the person did."""
    triplets_total: int
    """Triplets whose photo and materials were all scored."""

    @property
    def judged(self) -> list[PhotoRanking]:
        """Photos with at least one accepted material."""
        return [p for p in self.photos if p.hit_rank is not None]

    def top(self, k: int) -> float:
        """Share of judged photos with an accepted material among the ``k`` best."""
        judged = self.judged
        return sum(p.hit_rank <= k for p in judged) / len(judged) if judged else 0.0

    @property
    def triplet_accuracy(self) -> float:
        """Share of triplets ordered as the person did."""
        return self.triplets_right / self.triplets_total if self.triplets_total else 0.0


def agreement(judged: JudgedSet, table: Mapping[str, Mapping[str, float]], metric: str,
              higher_is_better: bool = False) -> Agreement:
    """Compare a distance table with the judgement.

    Args:
        judged: The judged set.
        table: ``table[photo][material]`` = the metric's value (every photo of the set).
        metric: Name of the metric that produced the table.
        higher_is_better: Direction of the values (``True`` for similarities).
    """
    sign = -1.0 if higher_is_better else 1.0
    rankings = []
    judged_materials = set(judged.materials)
    for p in judged.photos:
        row = table[p.photo]
        order = sorted((m for m in row if not judged_materials or m in judged_materials),
                       key=lambda m: (sign * row[m], m))
        ranks = [order.index(m) + 1 for m in p.accepted if m in order]
        rankings.append(PhotoRanking(p.photo, tuple(order[:3]), min(ranks) if ranks else None))
    right = total = 0
    for photo, closer, farther in judged.triplets:
        row = table.get(photo, {})
        if closer in row and farther in row:
            total += 1
            right += sign * row[closer] < sign * row[farther]
    return Agreement(metric, tuple(rankings), right, total)


def distance_table(metric: Metric, photos: Mapping[str, torch.Tensor],
                   materials: Mapping[str, torch.Tensor], size: int = 512,
                   batch: int = 8,
                   progress: Callable[[str], None] | None = None) -> dict[str, dict[str, float]]:
    """``table[photo][material]``: each material image described once, each photo once.

    The metric must offer ``distance(target_descriptor, candidates_descriptor)`` (the SWD
    family and ``appearance`` do); other metrics go through ``compare``.
    """
    names = list(materials)
    with torch.inference_mode():
        cands = [materials[n] for n in names]
        described: list[tuple[Sequence[str], object, torch.Tensor]] = []
        for i in range(0, len(names), batch):
            images = to_batch(cands[i:i + batch], size)
            desc = metric.describe(images) if hasattr(metric, "distance") else None
            described.append((names[i:i + batch], desc, images))
        table: dict[str, dict[str, float]] = {}
        for photo, image in photos.items():
            target = metric.describe(to_batch(image, size)[:1])
            row: dict[str, float] = {}
            for chunk, desc, images in described:
                values = metric.distance(target, desc) if desc is not None \
                    else metric.compare(target, images)
                row.update(zip(chunk, values.double().cpu().tolist(), strict=True))
            table[photo] = row
            if progress:
                progress(photo)
    return table

# SPDX-License-Identifier: GPL-3.0-or-later
"""The metric registry, ``MetricResult`` and the batched, target-caching ``Scorer``.

| name | what | needs | better |
|---|---|---|---|
| ``style`` | the paper's VGG19 Gram L1 + 0.1 x colour L1 | VGG19 weights | lower |
| ``appearance`` | multi-scale SWD of CIELAB colours and Lab texture patches | nothing | lower |
| ``texture-swd`` | Laplacian-patch SWD + 0.1 x colour L1 | nothing | lower |
| ``swd`` | ``swd-vgg19`` when VGG19 weights exist, else ``swd-pyramid`` | - | lower |
| ``swd-vgg19`` | SWD of VGG19 relu1_1..relu5_1 features | VGG19 weights | lower |
| ``swd-pyramid`` | SWD of Laplacian-pyramid 7x7 patches (Karras et al.) | nothing | lower |
| ``clip`` | CLIP image-embedding cosine similarity | CLIP model files | higher |

A result's ``name`` is always the metric that actually ran (``swd`` reports ``swd-vgg19`` or
``swd-pyramid``).
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import torch

from matfarm.scoring.appearance import Appearance
from matfarm.scoring.clip import ClipSimilarity
from matfarm.scoring.config import ScoringConfig
from matfarm.scoring.descriptors import DescriptorStore, image_key, storable
from matfarm.scoring.errors import MetricUnavailableError, UnknownMetricError
from matfarm.scoring.images import ImageLike, check_batch, decode_image, to_batch
from matfarm.scoring.style import StyleLoss
from matfarm.scoring.swd import VGGSWD, PyramidSWD
from matfarm.scoring.vgg import find_weights

log = logging.getLogger(__name__)


class Metric(Protocol):
    """What every metric implements: describe a target once, compare candidates to it."""

    name: str
    """Registry name of the metric that runs."""
    higher_is_better: bool
    """``True`` for similarities (CLIP), ``False`` for distances and losses."""

    def describe(self, images: torch.Tensor) -> Any:
        """Descriptor of ``[B, 3, H, W]`` images in [0, 1]."""

    def compare(self, target: Any, candidates: torch.Tensor) -> torch.Tensor:
        """``[B]`` values of candidates ``[B, 3, H, W]`` against a one-image descriptor."""


def _swd_auto(cfg: ScoringConfig) -> Metric:
    try:
        find_weights(cfg)
    except MetricUnavailableError:
        log.info("swd: no VGG19 weights, using Laplacian-pyramid patches")
        return PyramidSWD(cfg)
    return VGGSWD(cfg)


METRICS: dict[str, Callable[[ScoringConfig], Metric]] = {
    "style": StyleLoss,
    "appearance": Appearance,
    "texture-swd": lambda cfg: PyramidSWD(cfg, colour=True),
    "swd": _swd_auto,
    "swd-vgg19": VGGSWD,
    "swd-pyramid": PyramidSWD,
    "clip": ClipSimilarity,
}
"""Metric name -> factory. Factories raise ``MetricUnavailableError`` when files are absent."""
DEFAULT_METRIC = "appearance"
"""The weights-free metric: what ``auto`` means where the VGG19 weights are absent."""


def choose_metric(name: str, cfg: ScoringConfig | None = None) -> str:
    """``auto`` -> ``style`` where its VGG19 weights are present, else :data:`DEFAULT_METRIC`
    (the pipeline's and ``matfarm score``'s default); any other name is returned as it is."""
    if name != "auto":
        return name
    return "style" if availability("style", cfg).available else DEFAULT_METRIC


def get_metric(name: str, cfg: ScoringConfig | None = None) -> Metric:
    """Build the named metric.

    Raises:
        UnknownMetricError: ``name`` is not in :data:`METRICS`.
        MetricUnavailableError: Weights or model files it needs are absent.
    """
    if name not in METRICS:
        raise UnknownMetricError(f"unknown metric {name!r}; known: {', '.join(METRICS)}")
    return METRICS[name](cfg or ScoringConfig())


@dataclass(frozen=True)
class Availability:
    """Whether a metric can run here."""

    name: str
    """Registry name."""
    available: bool
    """``True`` when it could be built."""
    reason: str = ""
    """Why not (what is missing and where it goes); empty when available."""


def availability(name: str, cfg: ScoringConfig | None = None) -> Availability:
    """Try to build ``name`` and report whether it worked (builds the metric: may be slow)."""
    try:
        get_metric(name, cfg)
    except MetricUnavailableError as err:
        return Availability(name, False, err.reason)
    return Availability(name, True)


@dataclass(frozen=True)
class MetricResult:
    """Values of one metric for a batch of candidates against one target."""

    name: str
    """The metric that produced the values (e.g. ``swd-vgg19``, never the alias ``swd``)."""
    values: tuple[float, ...]
    """One value per candidate, in input order."""
    higher_is_better: bool = False
    """Direction of the metric."""

    def best(self) -> int:
        """Index of the best candidate."""
        pick = max if self.higher_is_better else min
        return pick(range(len(self.values)), key=self.values.__getitem__)


class Scorer:
    """One metric and one target whose descriptor is computed once."""

    def __init__(self, metric: Metric | str, target: ImageLike,
                 cfg: ScoringConfig | None = None) -> None:
        """Describe the target.

        Args:
            metric: A metric or its registry name.
            target: One image (tensor ``[3, H, W]`` / ``[1, 3, H, W]``, PIL image, array or
                path); resized to ``cfg.size`` squared (see :mod:`matfarm.scoring.images`).
            cfg: Config; its ``device`` (else the target tensor's device) is where scoring runs.
        """
        self.cfg = cfg or ScoringConfig()
        self.metric = get_metric(metric, self.cfg) if isinstance(metric, str) else metric
        device = torch.device(self.cfg.device) if self.cfg.device else None
        self.target = to_batch(target, self.cfg.size, device)[:1]
        self.device = self.target.device
        with torch.inference_mode():
            self._descriptor = self.metric.describe(self.target)

    @property
    def name(self) -> str:
        """Name of the metric that runs."""
        return self.metric.name

    def score_tensor(self, candidates: torch.Tensor) -> torch.Tensor:
        """Values for a ready ``[B, 3, S, S]`` batch (no resizing), in chunks of batch_size."""
        candidates = check_batch(candidates).to(self.device, torch.float32)
        step = max(1, self.cfg.batch_size)
        with torch.inference_mode():
            parts = [self.metric.compare(self._descriptor, candidates[i:i + step])
                     for i in range(0, candidates.shape[0], step)]
        return torch.cat(parts) if parts else torch.empty(0, device=self.device)

    def score(self, candidates: ImageLike | Sequence[ImageLike]) -> MetricResult:
        """Score candidates of any size and kind (resized like the target)."""
        batch = to_batch(candidates, self.cfg.size, self.device)
        values = self.score_tensor(batch).double().cpu().tolist()
        return MetricResult(self.metric.name, tuple(values), self.metric.higher_is_better)

    def score_encoded(self, images: Sequence[bytes],
                      store: DescriptorStore | None = None) -> MetricResult:
        """Score encoded images (JPEG/PNG bytes). With a ``store`` (and a metric that can be
        stored), each image's descriptor is read from it or computed and put there; the
        values are the same, bit for bit, as without."""
        if store is None or not storable(self.metric):
            return self.score([decode_image(data) for data in images])
        keys = [image_key(data) for data in images]
        values: list[float | None] = [None] * len(images)
        with torch.inference_mode():
            for i, key in enumerate(keys):
                desc = store.load(key, self.device)
                if desc is not None:
                    values[i] = self.metric.distance(self._descriptor, desc).double().item()
            missing = [i for i, v in enumerate(values) if v is None]
            if missing:
                with store.filling():  # one scorer describes, the others wait and read
                    for i in missing:
                        desc = store.load(keys[i], self.device)
                        if desc is None:
                            desc = self.metric.describe(
                                to_batch(decode_image(images[i]), self.cfg.size, self.device))
                            store.save(keys[i], desc)
                        values[i] = self.metric.distance(self._descriptor, desc).double().item()
        return MetricResult(self.metric.name, tuple(values), self.metric.higher_is_better)

    def store(self, root: str | Path) -> DescriptorStore:
        """A descriptor store for this scorer's metric and configuration under ``root``."""
        return DescriptorStore(root, self.metric, self.cfg)


def score(metric: str, target: ImageLike, candidates: ImageLike | Sequence[ImageLike],
          cfg: ScoringConfig | None = None) -> MetricResult:
    """One-shot :class:`Scorer` call."""
    return Scorer(metric, target, cfg).score(candidates)

# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's style loss: L1 between VGG19 Gram descriptors plus 0.1 x the colour term.

``style(pred, target) = mean|D(target) - D(pred)| + 0.1 * mean|pool32(target) - pool32(pred)|``
where ``D`` concatenates the flattened Gram matrices ``F F^T / (H W)`` of the pool1..pool5
outputs of the average-pooled VGG19 (610,304 values at 512x512: 64^2 + 128^2 + 256^2 + 2 x 512^2)
and ``pool32`` is a 32x32 average pool with stride 32 on the raw RGB in [0, 1].
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import torch

from matfarm.scoring.colour import colour_descriptor, l1_to_target
from matfarm.scoring.config import ScoringConfig
from matfarm.scoring.vgg import POOL_LAYERS, PlacedNetwork, VGG19Features, load_vgg19


def gram_descriptor(features: Sequence[torch.Tensor]) -> torch.Tensor:
    """Concatenated flattened Gram matrices, each normalised by its spatial size.

    Args:
        features: ``[B, C_i, H_i, W_i]`` tensors.

    Returns:
        ``[B, sum_i C_i^2]``.
    """
    grams = []
    for f in features:
        b, c, h, w = f.shape
        flat = f.reshape(b, c, h * w)
        grams.append((flat @ flat.transpose(1, 2) / (h * w)).reshape(b, c * c))
    return torch.cat(grams, dim=1)


@dataclass(frozen=True)
class StyleDescriptor:
    """What the style loss compares: Gram descriptor and colour descriptor."""

    grams: torch.Tensor
    """``[B, 610304]`` at 512x512 (pool1..pool5 Grams)."""
    colour: torch.Tensor
    """``[B, 768]`` at 512x512 (32x32-pooled RGB)."""


class StyleLoss:
    """The paper's ``--metric style`` (lower is better; 0 for identical images)."""

    name = "style"
    higher_is_better = False

    def __init__(self, cfg: ScoringConfig, network: VGG19Features | None = None) -> None:
        """Load the network.

        Args:
            cfg: Weights location and the colour term's weight and pool.
            network: An already built stack (tests); ``None`` loads it from ``cfg``.

        Raises:
            WeightsNotFoundError: No VGG19 checkpoint.
            WeightsFormatError: The checkpoint is not torchvision's VGG19 format.
        """
        self.cfg = cfg
        self._network = PlacedNetwork(network if network is not None else load_vgg19(cfg))

    def describe(self, images: torch.Tensor) -> StyleDescriptor:
        """Descriptors of a batch ``[B, 3, H, W]`` in [0, 1]."""
        feats = self._network.like(images)(images, POOL_LAYERS)
        return StyleDescriptor(gram_descriptor(feats),
                               colour_descriptor(images, self.cfg.colour_pool))

    def compare(self, target: StyleDescriptor, candidates: torch.Tensor) -> torch.Tensor:
        """Style loss of each candidate ``[B, 3, H, W]`` against a target descriptor; ``[B]``."""
        cand = self.describe(candidates)
        return l1_to_target(target.grams, cand.grams) \
            + self.cfg.colour_weight * l1_to_target(target.colour, cand.colour)


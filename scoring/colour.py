# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's low-frequency colour term: L1 between average-pooled RGB images."""

from __future__ import annotations

import torch
import torch.nn.functional as F  # noqa: N812

from matfarm.errors import InputError


def colour_descriptor(images: torch.Tensor, pool: int = 32) -> torch.Tensor:
    """RGB averaged over ``pool`` x ``pool`` blocks (stride ``pool``), flattened.

    Args:
        images: ``[B, 3, H, W]`` in [0, 1]; H and W at least ``pool``.
        pool: Block side in pixels (32 in the paper: 16x16x3 = 768 values at 512x512).

    Returns:
        ``[B, 3 * (H // pool) * (W // pool)]``.
    """
    if min(images.shape[-2:]) < pool:
        raise InputError(f"images must be at least {pool}x{pool} pixels for the colour term")
    return F.avg_pool2d(images, kernel_size=pool, stride=pool).flatten(1)


def l1_to_target(target: torch.Tensor, candidates: torch.Tensor) -> torch.Tensor:
    """Mean absolute difference between one descriptor and each of a batch.

    Args:
        target: ``[1, D]`` (or ``[D]``).
        candidates: ``[B, D]``.

    Returns:
        ``[B]``.
    """
    if target.shape[-1] != candidates.shape[-1]:
        raise InputError(f"descriptor lengths differ ({target.shape[-1]} vs "
                         f"{candidates.shape[-1]}): score images of one size")
    return (candidates - target.reshape(1, -1)).abs().mean(dim=1)

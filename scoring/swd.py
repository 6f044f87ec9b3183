# SPDX-License-Identifier: GPL-3.0-or-later
"""Sliced Wasserstein distances between distributions of local image features.

Three metrics share the machinery here:

* ``swd-pyramid``: Karras et al. 2018 (PGGAN) protocol, re-implemented from the paper's text.
  Laplacian pyramid (5x5 binomial kernel [1, 4, 6, 4, 1] / 16); random 7x7 RGB patches (147
  values) per band; each set of patches normalised per colour channel (its own mean and
  standard deviation, as Karras normalises each descriptor set); sliced Wasserstein-1 over
  fixed random unit directions; averaged over the band-pass levels. By default
  (``swd_octave_shift=1``) the band pairing may also slide by one octave (target band i
  against candidate band i +- 1) and the smallest mean counts, so the same texture seen at
  twice or half the scale (a re-crop resized to 512 px) still matches; 0 gives the plain,
  fully scale-sensitive protocol. The low-pass residual is left out: at 16 px a 7x7 patch
  is a third of the image, so it measures layout, not texture, and low frequencies are what
  the colour term is for.
* ``texture-swd``: ``swd-pyramid`` + 0.1 x the paper's 32x32-pooled colour L1 (the weights-free
  stand-in for ``style``).
* ``swd-vgg19``: Heitz et al. 2021: sliced Wasserstein-2 (mean squared difference of sorted
  projections) between the feature vectors of VGG19 layers relu1_1, relu2_1, relu3_1, relu4_1
  and relu5_1 (average-pooled stack, as for ``style``), averaged over layers.

Projection directions and patch positions come from ``ScoringConfig.seed``, so a metric is a
deterministic function of its inputs, and an image compared with itself gives exactly 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F  # noqa: N812

from matfarm.errors import InputError
from matfarm.scoring.colour import colour_descriptor, l1_to_target
from matfarm.scoring.config import ScoringConfig
from matfarm.scoring.vgg import PlacedNetwork, VGG19Features, load_vgg19

PATCH = 7
"""Side of the Karras neighbourhoods (pixels)."""
VGG_LAYERS = ("relu1_1", "relu2_1", "relu3_1", "relu4_1", "relu5_1")
"""Layers whose feature distributions ``swd-vgg19`` compares."""
_BINOMIAL = (1.0, 4.0, 6.0, 4.0, 1.0)


def random_directions(dim: int, count: int, seed: int, like: torch.Tensor) -> torch.Tensor:
    """``[dim, count]`` unit vectors, drawn on the CPU from ``seed`` (device independent)."""
    gen = torch.Generator().manual_seed(seed)
    d = torch.randn(dim, count, generator=gen, dtype=torch.float64)
    d = d / d.norm(dim=0, keepdim=True)
    return d.to(device=like.device, dtype=like.dtype)


def sorted_projections(points: torch.Tensor, directions: torch.Tensor,
                       contiguous: bool = False) -> torch.Tensor:
    """Project point sets and sort each projection.

    Args:
        points: ``[B, N, D]``.
        directions: ``[D, K]``.
        contiguous: Return a contiguous tensor (faster, for callers that only pick values
            from it); by default the result is laid out as ``torch.sort`` lays it out, so
            that sums over it add in the same order as ever (the same losses, bit for bit).

    Returns:
        ``[B, K, N]``, sorted along the last axis.
    """
    projected = (points @ directions).transpose(1, 2)
    if projected.device.type != "cpu" or projected.dtype != torch.float32:
        return torch.sort(projected, dim=-1).values
    ordered = sort_rows_f32(projected)
    return ordered if contiguous else torch.empty_like(projected).copy_(ordered)


def sort_rows_f32(values: torch.Tensor) -> torch.Tensor:
    """``torch.sort(values, dim=-1).values`` (contiguous) for CPU float32, ~2x as fast here.

    Each float's bits become an integer of the same order (negatives have their magnitude
    bits flipped), its row number goes in the upper 32 bits, and the one flat int64 sort
    that results (a radix sort in torch; a float sort along a dimension is a comparison sort
    per row) is turned back into floats. The values are the very same but for the sign of
    zero (``-0.0`` comes back as ``0.0``, equal to it). The descriptors' sorts are most of
    the ``appearance`` metric's time. Not for NaN (the images are clamped).
    """
    shape = values.shape
    bits = (values + 0.0).contiguous().view(torch.int32)  # + 0.0: no -0.0 left
    keys = (bits ^ ((bits >> 31) & 0x7FFFFFFF)).to(torch.int64) + (1 << 31)
    rows = torch.arange(keys.numel() // shape[-1], dtype=torch.int64).view(*shape[:-1], 1)
    ordered = torch.sort((keys + (rows << 32)).flatten(), stable=True).values.view(shape)
    bits = ((ordered & 0xFFFFFFFF) - (1 << 31)).to(torch.int32)
    return (bits ^ ((bits >> 31) & 0x7FFFFFFF)).view(torch.float32)


def resample_sorted(values: torch.Tensor, n: int) -> torch.Tensor:
    """Empirical quantiles of sorted ``[..., M]`` at ``n`` evenly spaced levels (linear)."""
    m = values.shape[-1]
    if m == n:
        return values
    pos = ((torch.arange(n, device=values.device, dtype=values.dtype) + 0.5) * m / n - 0.5)
    pos = pos.clamp(0, m - 1)
    lo = pos.floor().long()
    hi = (lo + 1).clamp(max=m - 1)
    frac = pos - lo.to(pos.dtype)
    return values[..., lo] * (1 - frac) + values[..., hi] * frac


def sliced_distance(target: torch.Tensor, candidates: torch.Tensor, power: int = 1
                    ) -> torch.Tensor:
    """Sliced Wasserstein distance from sorted projections.

    Args:
        target: ``[1, K, M]`` sorted projections of the target's points.
        candidates: ``[B, K, N]`` sorted projections of each candidate's points; sets of
            different sizes are compared through their quantiles at the smaller count.
        power: 1 for SW1 (mean absolute difference), 2 for SW2 squared (mean squared).

    Returns:
        ``[B]``: the mean over directions and quantiles.
    """
    n = min(target.shape[-1], candidates.shape[-1])
    diff = resample_sorted(candidates, n) - resample_sorted(target, n)
    return (diff.abs() if power == 1 else diff.square()).mean(dim=(1, 2))


def _blur(images: torch.Tensor, gain: float = 1.0) -> torch.Tensor:
    """Separable 5x5 binomial blur with reflected borders; ``gain`` scales the result."""
    k1 = torch.tensor(_BINOMIAL, device=images.device, dtype=images.dtype) * (gain ** 0.5 / 16)
    c = images.shape[1]
    rows = k1.view(1, 1, 1, 5).expand(c, 1, 1, 5)
    cols = k1.view(1, 1, 5, 1).expand(c, 1, 5, 1)
    x = F.conv2d(F.pad(images, (2, 2, 0, 0), mode="reflect"), rows, groups=c)
    return F.conv2d(F.pad(x, (0, 0, 2, 2), mode="reflect"), cols, groups=c)


def blur_down(images: torch.Tensor) -> torch.Tensor:
    """One Gaussian-pyramid step down: binomial blur, then every second pixel."""
    return _blur(images)[:, :, ::2, ::2]


def blur_up(images: torch.Tensor, height: int, width: int) -> torch.Tensor:
    """One pyramid step up to ``height`` x ``width``: zero insertion, then a 4x binomial blur."""
    b, c, h, w = images.shape
    z = images.new_zeros(b, c, height, width)
    z[:, :, ::2, ::2] = images
    return _blur(z, gain=4.0)


_down, _up = blur_down, blur_up


def laplacian_pyramid(images: torch.Tensor, min_size: int = 16) -> list[torch.Tensor]:
    """Band-pass levels, finest first, then the low-pass residual.

    Args:
        images: ``[B, C, H, W]``.
        min_size: Stop once the smaller side is at most this (the residual's size).

    Returns:
        ``[band_0, ..., band_{n-1}, residual]``; ``band_i`` is ``2^i`` times smaller than the
        input.
    """
    levels = []
    current = images
    while min(current.shape[-2:]) > min_size:
        smaller = _down(current)
        levels.append(current - _up(smaller, *current.shape[-2:]))
        current = smaller
    levels.append(current)
    return levels


def patch_positions(height: int, width: int, count: int, seed: int,
                    device: torch.device) -> torch.Tensor:
    """Top-left corners ``[N, 2]`` (y, x) of up to ``count`` distinct 7x7 patches."""
    ny, nx = height - PATCH + 1, width - PATCH + 1
    total = ny * nx
    gen = torch.Generator().manual_seed(seed)
    flat = torch.arange(total) if total <= count else torch.randperm(total, generator=gen)[:count]
    return torch.stack((flat // nx, flat % nx), dim=1).to(device)


def gather_patches(level: torch.Tensor, corners: torch.Tensor) -> torch.Tensor:
    """``[B, N, C*49]`` patch vectors (channel-major) at ``corners`` of ``[B, C, H, W]``."""
    offs = torch.arange(PATCH, device=level.device)
    ys = (corners[:, 0, None, None] + offs[None, :, None]).expand(-1, PATCH, PATCH)
    xs = (corners[:, 1, None, None] + offs[None, None, :]).expand(-1, PATCH, PATCH)
    b, c = level.shape[:2]
    return level[:, :, ys, xs].permute(0, 2, 1, 3, 4).reshape(b, corners.shape[0], -1)


def normalise_per_channel(patches: torch.Tensor, channels: int = 3) -> torch.Tensor:
    """Give each colour channel of each set zero mean and unit standard deviation.

    Args:
        patches: ``[B, N, C*P]`` channel-major patch vectors (one set per batch entry).
        channels: ``C``.
    """
    b, n, d = patches.shape
    x = patches.reshape(b, n, channels, d // channels)
    mean = x.mean(dim=(1, 3), keepdim=True)
    std = x.std(dim=(1, 3), keepdim=True).clamp_min(1e-6)
    return ((x - mean) / std).reshape(b, n, d)


class PyramidSWD:
    """``swd-pyramid`` (and, with ``colour=True``, ``texture-swd``). No weights needed."""

    higher_is_better = False

    def __init__(self, cfg: ScoringConfig, colour: bool = False) -> None:
        """Configure.

        Args:
            cfg: Seed, directions, patches per level, pyramid depth, colour weight and pool.
            colour: Add ``cfg.colour_weight`` x the paper's colour term (``texture-swd``).
        """
        self.cfg = cfg
        self.colour = colour
        self.name = "texture-swd" if colour else "swd-pyramid"

    def _level_sets(self, images: torch.Tensor) -> list[torch.Tensor]:
        bands = laplacian_pyramid(images, self.cfg.swd_min_size)[:-1]
        if not bands:
            bands = [images - _blur(images)]
        dirs = random_directions(3 * PATCH * PATCH, self.cfg.swd_directions, self.cfg.seed,
                                 images)
        sets = []
        for i, band in enumerate(bands):
            corners = patch_positions(*band.shape[-2:], self.cfg.swd_patches,
                                      self.cfg.seed + 1 + i, band.device)
            patches = normalise_per_channel(gather_patches(band, corners))
            sets.append(sorted_projections(patches, dirs))
        return sets

    def describe(self, images: torch.Tensor) -> PyramidDescriptor:
        """Sorted projections per level (and colour descriptor) of ``[B, 3, H, W]``."""
        if min(images.shape[-2:]) < 2 * PATCH:
            raise InputError(f"images must be at least {2 * PATCH} px for swd")
        colour = colour_descriptor(images, self.cfg.colour_pool) if self.colour else None
        return PyramidDescriptor(self._level_sets(images), colour)

    def compare(self, target: PyramidDescriptor, candidates: torch.Tensor) -> torch.Tensor:
        """Distance of each candidate ``[B, 3, H, W]`` to the target; ``[B]``."""
        return self.distance(target, self.describe(candidates))

    def distance(self, target: PyramidDescriptor, candidates: PyramidDescriptor
                 ) -> torch.Tensor:
        """Distance between a one-image descriptor and a batch's descriptors; ``[B]``."""
        dist = octave_tolerant_distance(target.levels, candidates.levels,
                                        self.cfg.swd_octave_shift)
        if self.colour and target.colour is not None and candidates.colour is not None:
            dist = dist + self.cfg.colour_weight * l1_to_target(target.colour, candidates.colour)
        return dist


def octave_tolerant_distance(target: list[torch.Tensor], candidates: list[torch.Tensor],
                             max_shift: int) -> torch.Tensor:
    """Mean per-band SW1, minimised over pairing target band i with candidate band i + s.

    Args:
        target: Sorted projections ``[1, K, N_i]`` per band, finest first.
        candidates: The same for ``B`` candidates, ``[B, K, N_i]``.
        max_shift: Largest ``|s|`` tried (0: plain band-to-band comparison). Shifts that
            would leave fewer than two band pairs are skipped.

    Returns:
        ``[B]``.
    """
    n = min(len(target), len(candidates))

    def paired(shift: int) -> list[tuple[torch.Tensor, torch.Tensor]]:
        return [(target[i], candidates[i + shift]) for i in range(n) if 0 <= i + shift < n]

    best = torch.stack([sliced_distance(t, c) for t, c in paired(0)]).mean(dim=0)
    for shift in (s for k in range(1, max_shift + 1) for s in (-k, k)):
        pairs = paired(shift)
        if len(pairs) >= 2:
            d = torch.stack([sliced_distance(t, c) for t, c in pairs]).mean(dim=0)
            best = torch.minimum(best, d)
    return best


@dataclass(frozen=True)
class PyramidDescriptor:
    """Sorted random projections of the 7x7 patches of each pyramid band."""

    levels: list[torch.Tensor]
    """``[B, K, N_level]`` per band, finest first."""
    colour: torch.Tensor | None
    """``[B, 768]`` at 512x512 for ``texture-swd``; ``None`` for ``swd-pyramid``."""


class VGGSWD:
    """``swd-vgg19``: Heitz et al.'s sliced Wasserstein on VGG19 feature distributions."""

    name = "swd-vgg19"
    higher_is_better = False

    def __init__(self, cfg: ScoringConfig, network: VGG19Features | None = None) -> None:
        """Load the network (see :class:`matfarm.scoring.style.StyleLoss`).

        Raises:
            WeightsNotFoundError: No VGG19 checkpoint.
            WeightsFormatError: The checkpoint is not torchvision's VGG19 format.
        """
        self.cfg = cfg
        self._network = PlacedNetwork(network if network is not None else load_vgg19(cfg))

    def describe(self, images: torch.Tensor) -> list[torch.Tensor]:
        """Sorted projections ``[B, K, N]`` of the features of each layer."""
        feats = self._network.like(images)(images, VGG_LAYERS)
        out = []
        for i, f in enumerate(feats):
            b, c, h, w = f.shape
            points = f.reshape(b, c, h * w).transpose(1, 2)
            if h * w > self.cfg.swd_vgg_points:
                gen = torch.Generator().manual_seed(self.cfg.seed + 101 + i)
                keep = torch.randperm(h * w, generator=gen)[:self.cfg.swd_vgg_points]
                points = points[:, keep.to(f.device)]
            dirs = random_directions(c, self.cfg.swd_directions, self.cfg.seed + 11 + i, f)
            out.append(sorted_projections(points, dirs))
        return out

    def compare(self, target: list[torch.Tensor], candidates: torch.Tensor) -> torch.Tensor:
        """SW2^2 averaged over layers for each candidate; ``[B]``."""
        cand = self.describe(candidates)
        return torch.stack([sliced_distance(t, c, power=2)
                            for t, c in zip(target, cand, strict=True)]).mean(dim=0)

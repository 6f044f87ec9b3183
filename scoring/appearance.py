# SPDX-License-Identifier: GPL-3.0-or-later
"""``appearance``: a weights-free, colour-aware distance between material images.

Built to agree with a person choosing a material for a photo (``tests/data/judged``), in the
spirit of MS-SWD (He et al., ECCV 2024: sliced Wasserstein distances between CIELAB
distributions over a Gaussian pyramid). Both images are taken to CIELAB (D65, L in 0..100),
so every distance is in Lab units (about one just-noticeable difference each).

For each scale ``l`` of a 5x5-binomial Gaussian pyramid, starting at ``appearance_size`` px
and halving down to ``swd_min_size``:

* **colour**: the distribution of Lab pixels of Gaussian level ``l`` (the colours seen at that
  scale; coarse levels carry the local means, so mean colour, spread and their scale all
  count), compared by sliced Wasserstein-1 over ``appearance_colour_dirs`` random directions
  in Lab;
* **texture**: the distribution of raw 5x5 Lab patches of the Laplacian band ``l`` (contrast,
  colour of the detail and its structure at that scale; nothing is normalised away),
  sliced Wasserstein-1 over ``swd_directions`` random directions.

``d_l = colour_l + appearance_texture_weight * texture_l``. As in ``texture-swd``, the
levels may be paired one octave apart (target level ``i`` with candidate level ``i + s``,
``|s| <= swd_octave_shift``, the mean over the pairs taken and the smallest mean kept), so
a photo of the same material at twice the scale still matches.

Flash highlight: the photos this is for (phone flash) and the studio renders (a point light
at the camera) both have a bright spot near the centre. Samples are drawn only outside a
centred disk of radius ``appearance_highlight_radius`` x side, and each sorted projection
is kept as ``appearance_quantiles`` quantiles evenly spaced in ``[trim, 1 - trim]``
(``appearance_trim``), so a few specular pixels cannot dominate (and a descriptor is small
enough to cache: ``scoring.descriptors``). Positions and directions come from
``ScoringConfig.seed``: an image compared with itself scores exactly 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F  # noqa: N812

from matfarm.errors import InputError
from matfarm.scoring.config import ScoringConfig
from matfarm.scoring.swd import (
    blur_down,
    blur_up,
    random_directions,
    sorted_projections,
)

TEXTURE_PATCH = 5
"""Side of the Laplacian-band neighbourhoods (pixels)."""
_D65 = (0.95047, 1.0, 1.08883)
_SRGB_TO_XYZ = ((0.4124564, 0.3575761, 0.1804375),
                (0.2126729, 0.7151522, 0.0721750),
                (0.0193339, 0.1191920, 0.9503041))


def srgb_to_linear(images: torch.Tensor) -> torch.Tensor:
    """sRGB-encoded ``[B, 3, H, W]`` in [0, 1] to linear-light RGB."""
    x = images.clamp(0.0, 1.0)
    return torch.where(x <= 0.04045, x / 12.92, ((x + 0.055) / 1.055) ** 2.4)


def linear_to_lab(linear: torch.Tensor) -> torch.Tensor:
    """Linear sRGB ``[B, 3, H, W]`` to CIELAB (D65 white, L in 0..100 for Y in 0..1)."""
    m = torch.tensor(_SRGB_TO_XYZ, dtype=linear.dtype, device=linear.device)
    xyz = torch.einsum("ij,bjhw->bihw", m, linear)
    white = torch.tensor(_D65, dtype=linear.dtype, device=linear.device).view(1, 3, 1, 1)
    t = xyz / white
    eps = (6.0 / 29.0) ** 3
    f = torch.where(t > eps, t.clamp_min(eps) ** (1.0 / 3.0),
                    t / (3 * (6.0 / 29.0) ** 2) + 4.0 / 29.0)
    return torch.stack((116.0 * f[:, 1] - 16.0, 500.0 * (f[:, 0] - f[:, 1]),
                        200.0 * (f[:, 1] - f[:, 2])), dim=1)


def srgb_to_lab(images: torch.Tensor) -> torch.Tensor:
    """sRGB ``[B, 3, H, W]`` in [0, 1] to CIELAB (D65 white, L in 0..100)."""
    return linear_to_lab(srgb_to_linear(images))


def outside_disk(height: int, width: int, radius: float, margin: int) -> torch.Tensor:
    """Flat indices of the pixels whose ``margin``-wide patch fits in the image and whose
    centre lies outside the centred disk of ``radius`` x the smaller side."""
    ys = torch.arange(height - margin + 1, dtype=torch.float64) + (margin - 1) / 2
    xs = torch.arange(width - margin + 1, dtype=torch.float64) + (margin - 1) / 2
    dy = (ys - (height - 1) / 2)[:, None]
    dx = (xs - (width - 1) / 2)[None, :]
    keep = (dy.square() + dx.square()).sqrt() >= radius * min(height, width)
    return torch.nonzero(keep.flatten()).flatten()


def _positions(height: int, width: int, margin: int, count: int, cfg: ScoringConfig,
               seed: int) -> torch.Tensor:
    """``[N, 2]`` top-left corners: up to ``count`` of the allowed ones, seeded."""
    allowed = outside_disk(height, width, cfg.appearance_highlight_radius, margin)
    if allowed.numel() == 0:  # a tiny level: the disk covers it all, use every position
        allowed = torch.arange((height - margin + 1) * (width - margin + 1))
    if allowed.numel() > count:
        gen = torch.Generator().manual_seed(seed)
        allowed = allowed[torch.randperm(allowed.numel(), generator=gen)[:count]]
    nx = width - margin + 1
    return torch.stack((allowed // nx, allowed % nx), dim=1)


def _patches(level: torch.Tensor, corners: torch.Tensor, side: int) -> torch.Tensor:
    """``[B, N, C*side*side]`` neighbourhoods of ``[B, C, H, W]`` at ``corners``."""
    corners = corners.to(level.device)
    offs = torch.arange(side, device=level.device)
    ys = (corners[:, 0, None, None] + offs[None, :, None]).expand(-1, side, side)
    xs = (corners[:, 1, None, None] + offs[None, None, :]).expand(-1, side, side)
    b, c = level.shape[:2]
    return level[:, :, ys, xs].permute(0, 2, 1, 3, 4).reshape(b, corners.shape[0], -1)


def trimmed_quantiles(values: torch.Tensor, count: int, trim: float) -> torch.Tensor:
    """``count`` quantiles of sorted ``[..., M]``, at levels evenly spaced over the central
    ``[trim, 1 - trim]`` (linear interpolation, the convention of ``resample_sorted``).

    Every projection of every level is kept this way: sets of different sizes (levels
    paired an octave apart) compare directly, a few extreme values (specular pixels) are
    left out, and a descriptor has a fixed, small size (it is cached on disk).
    """
    m = values.shape[-1]
    levels = trim + (1.0 - 2.0 * trim) * (
        torch.arange(count, dtype=torch.float64) + 0.5) / count
    pos = (levels * m - 0.5).clamp(0, m - 1)
    lo = pos.floor().long()
    hi = (lo + 1).clamp(max=m - 1)
    frac = (pos - lo.to(torch.float64)).to(device=values.device, dtype=values.dtype)
    lo, hi = lo.to(values.device), hi.to(values.device)
    return values[..., lo] * (1 - frac) + values[..., hi] * frac


def quantile_sw1(target: torch.Tensor, candidates: torch.Tensor) -> torch.Tensor:
    """Sliced Wasserstein-1 between trimmed quantile functions.

    Args:
        target: ``[1, K, Q]`` quantiles (:func:`trimmed_quantiles`) of the target's
            projections.
        candidates: ``[B, K, Q]`` the same for each candidate.

    Returns:
        ``[B]``: mean absolute difference over directions and quantiles.
    """
    # inner mean first: one sequential sum per direction, so the value does not depend on
    # how many threads share the reduction (a scorer in a Ray actor has fewer)
    return (candidates - target).abs().mean(dim=2).mean(dim=1)


@dataclass(frozen=True)
class AppearanceDescriptor:
    """Sorted projections of every level, finest first."""

    colour: list[torch.Tensor]
    """``[B, K_colour, Q]`` per Gaussian level: trimmed quantiles of the projected Lab
    pixels."""
    texture: list[torch.Tensor]
    """``[B, K, Q]`` per Laplacian band: the same of the raw 5x5 Lab patches."""
    lightness: torch.Tensor
    """``[B]`` median L* outside the highlight disk (taken out of the colour samples)."""


class Appearance:
    """The ``appearance`` metric (module docstring). Lower is closer; 0 means identical."""

    name = "appearance"
    higher_is_better = False
    descriptor_type = AppearanceDescriptor
    """What :meth:`describe` returns (``scoring.descriptors`` stores them)."""

    def __init__(self, cfg: ScoringConfig) -> None:
        """Configure from ``cfg`` (seed, directions, sample counts, sizes, weights)."""
        self.cfg = cfg

    def _lab(self, images: torch.Tensor) -> torch.Tensor:
        """Lab at ``appearance_size`` (blurred down in linear light)."""
        size = self.cfg.appearance_size
        linear = srgb_to_linear(images.double())
        while min(linear.shape[-2:]) >= 2 * size:
            linear = blur_down(linear)
        if min(linear.shape[-2:]) > size:
            linear = F.interpolate(linear, size=(size, size), mode="bilinear", antialias=True,
                                   align_corners=False)
        return linear_to_lab(linear).to(images.dtype)

    def _levels(self, lab: torch.Tensor) -> tuple[list[torch.Tensor], list[torch.Tensor]]:
        gauss, bands = [], []
        while min(lab.shape[-2:]) > self.cfg.swd_min_size:
            smaller = blur_down(lab)
            gauss.append(lab)
            bands.append(lab - blur_up(smaller, *lab.shape[-2:]))
            lab = smaller
        if not gauss:
            raise InputError(f"images must be larger than {self.cfg.swd_min_size} px "
                             "for appearance")
        return gauss, bands

    def describe(self, images: torch.Tensor) -> AppearanceDescriptor:
        """Descriptor of ``[B, 3, H, W]`` sRGB images in [0, 1].

        Each image is described on its own: the convolution and matrix kernels sum in an
        order that depends on the batch size, and a loss must not change in its last digits
        with the other images that happen to share its batch (a resumed job must end with
        the same result as an uninterrupted one).
        """
        if images.shape[0] > 1:
            parts = [self._describe_one(images[i:i + 1].clone()) for i in range(images.shape[0])]
            return AppearanceDescriptor(
                [torch.cat(level) for level in zip(*(p.colour for p in parts), strict=True)],
                [torch.cat(level) for level in zip(*(p.texture for p in parts), strict=True)],
                torch.cat([p.lightness for p in parts]))
        return self._describe_one(images)

    def _describe_one(self, images: torch.Tensor) -> AppearanceDescriptor:
        cfg = self.cfg
        lab = self._lab(images)
        keep = outside_disk(*lab.shape[-2:], cfg.appearance_highlight_radius, 1)
        median = torch.quantile(lab[:, 0].flatten(1)[:, keep.to(lab.device)], 0.5, dim=1)
        lab = lab.clone()
        lab[:, 0] -= median.view(-1, 1, 1)
        gauss, bands = self._levels(lab)
        cdirs = random_directions(3, cfg.appearance_colour_dirs, cfg.seed + 7, lab)
        tdirs = random_directions(3 * TEXTURE_PATCH ** 2, cfg.swd_directions, cfg.seed + 8,
                                  lab)
        q, trim = cfg.appearance_quantiles, cfg.appearance_trim
        colour, texture = [], []
        for i, (g, band) in enumerate(zip(gauss, bands, strict=True)):
            pix = _positions(*g.shape[-2:], 1, cfg.swd_patches, cfg, cfg.seed + 31 + i)
            colour.append(trimmed_quantiles(
                sorted_projections(_patches(g, pix, 1), cdirs, contiguous=True), q, trim)
                .contiguous())
            pat = _positions(*band.shape[-2:], TEXTURE_PATCH, cfg.swd_patches, cfg,
                             cfg.seed + 61 + i)
            texture.append(trimmed_quantiles(
                sorted_projections(_patches(band, pat, TEXTURE_PATCH), tdirs, contiguous=True),
                q, trim)
                .contiguous())
        return AppearanceDescriptor(colour, texture, median)

    def level_distances(self, target: AppearanceDescriptor,
                        candidates: AppearanceDescriptor) -> tuple[torch.Tensor, torch.Tensor]:
        """``([L, B] colour, [L, B] texture)`` distances, level by level (no pairing)."""
        colour = torch.stack([quantile_sw1(t, c)
                              for t, c in zip(target.colour, candidates.colour, strict=True)])
        texture = torch.stack([quantile_sw1(t, c) for t, c in
                               zip(target.texture, candidates.texture, strict=True)])
        return colour, texture

    def distance(self, target: AppearanceDescriptor, candidates: AppearanceDescriptor
                 ) -> torch.Tensor:
        """``[B]`` distances of a batch's descriptors to a one-image descriptor (row by row,
        so that a value is the same bit for bit whatever else shares its batch)."""
        b = candidates.lightness.shape[0]
        if b > 1:
            # clones: a row view starts mid-buffer, and the vectorised sums align differently
            return torch.cat([self._distance_one(target, AppearanceDescriptor(
                [c[i:i + 1].clone() for c in candidates.colour],
                [t[i:i + 1].clone() for t in candidates.texture],
                candidates.lightness[i:i + 1].clone())) for i in range(b)])
        return self._distance_one(target, candidates)

    def _distance_one(self, target: AppearanceDescriptor, candidates: AppearanceDescriptor
                      ) -> torch.Tensor:
        w = self.cfg.appearance_texture_weight
        n = min(len(target.colour), len(candidates.colour))

        def level(i: int, j: int) -> torch.Tensor:
            return (quantile_sw1(target.colour[i], candidates.colour[j])
                    + w * quantile_sw1(target.texture[i], candidates.texture[j]))

        best = torch.stack([level(i, i) for i in range(n)]).mean(dim=0)
        for k in range(1, self.cfg.swd_octave_shift + 1):
            for s in (-k, k):
                pairs = [(i, i + s) for i in range(n) if 0 <= i + s < n]
                if len(pairs) >= 2:
                    d = torch.stack([level(i, j) for i, j in pairs]).mean(dim=0)
                    best = torch.minimum(best, d)
        gap = (candidates.lightness - target.lightness.reshape(1)).abs()
        excess = (gap - self.cfg.appearance_lightness_tolerance).clamp_min(0.0)
        return best + self.cfg.appearance_lightness_weight * excess

    def compare(self, target: AppearanceDescriptor, candidates: torch.Tensor) -> torch.Tensor:
        """Distance of each candidate ``[B, 3, H, W]`` to the target; ``[B]``."""
        return self.distance(target, self.describe(candidates))

# SPDX-License-Identifier: GPL-3.0-or-later
"""``ScoringConfig``: where weights live and the knobs of every metric."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from matfarm.settings import Settings

VGG19_FILE = "vgg19-dcbb9e9d.pth"
"""File name of torchvision's ``VGG19_Weights.IMAGENET1K_V1`` checkpoint."""
DEFAULT_CLIP_MODEL = "openai/clip-vit-base-patch32"
"""Hugging Face model id used for the CLIP metric unless configured otherwise."""


@dataclass(frozen=True)
class ScoringConfig:
    """Settings of the metrics. Defaults reproduce the paper where it defines a value."""

    vgg19_weights: str | None = None
    """Explicit path of the VGG19 checkpoint; ``None``: look in the torch hub cache."""
    torch_home: str | None = None
    """torch hub root; the checkpoint is ``<torch_home>/hub/checkpoints/vgg19-dcbb9e9d.pth``.
    ``None``: ``~/.cache/torch``."""
    clip_model: str = DEFAULT_CLIP_MODEL
    """Hugging Face id of the CLIP model (looked up in ``hf_cache`` when ``clip_dir`` is unset)."""
    clip_dir: str | None = None
    """Local folder holding a saved CLIP model (``config.json``, weights,
    ``preprocessor_config.json``); ``None``: use the Hugging Face cache."""
    hf_cache: str | None = None
    """Hugging Face hub cache folder; ``None``: transformers' default."""
    size: int = 512
    """Side (pixels) that the scorer resizes inputs to; the paper's inputs are 512x512."""
    device: str | None = None
    """torch device for the scorer; ``None``: the target image's device."""
    batch_size: int = 8
    """Candidates pushed through a network at once (memory bound, not a result change)."""
    colour_weight: float = 0.1
    """Weight of the L1 term on 32x32-average-pooled RGB (0.1 in the paper)."""
    colour_pool: int = 32
    """Average-pooling kernel and stride (pixels) of the colour term (32 in the paper)."""
    seed: int = 0
    """Seed of the random projections and patch positions of the SWD metrics."""
    swd_directions: int = 128
    """Random projection directions per pyramid level or VGG layer."""
    swd_patches: int = 4096
    """7x7 patches sampled per pyramid level (fewer when the level has fewer)."""
    swd_min_size: int = 16
    """Laplacian pyramid: the coarsest level is the first one at most this many pixels wide."""
    swd_octave_shift: int = 1
    """``texture-swd``/``swd-pyramid``: pyramid bands may be paired up to this many octaves
    apart, the best pairing counting (0: plain band-to-band, fully scale-sensitive)."""
    appearance_size: int = 256
    """``appearance``: side (pixels) of the finest pyramid level; larger inputs are
    blurred down to it (detail finer than 2 px of a 256 px view is noise and JPEG)."""
    appearance_texture_weight: float = 0.5
    """``appearance``: weight of each level's texture distance next to its colour distance."""
    appearance_lightness_tolerance: float = 20.0
    """``appearance``: median-L* differences up to this are free (a photo's exposure is
    arbitrary: a flash photo of a material can sit 1-1.5 stops, about 20 L*, off the
    studio render of the same material); each image's median L* is taken out of its colour
    samples, so overall lightness counts only through this term."""
    appearance_lightness_weight: float = 0.25
    """``appearance``: weight per L* unit of median-lightness difference beyond the
    tolerance."""
    appearance_colour_dirs: int = 32
    """``appearance``: random directions in Lab for the colour distributions."""
    appearance_highlight_radius: float = 0.15
    """``appearance``: samples are drawn outside a centred disk of this radius (fraction of
    the image side), where the flash highlight of photos and studio renders sits."""
    appearance_trim: float = 0.02
    """``appearance``: fraction of quantiles left out at each end of every projection."""
    appearance_quantiles: int = 128
    """``appearance``: quantiles kept of every sorted projection (evenly spaced between the
    trimmed ends); the distance between two images is that of these quantile functions."""
    swd_vgg_points: int = 16384
    """VGG-feature SWD: feature vectors sampled per layer (all when the layer has fewer)."""

    def replace(self, **changes: object) -> ScoringConfig:
        """A copy with some fields changed."""
        return dataclasses.replace(self, **changes)

    @property
    def vgg19_hub_path(self) -> Path:
        """Where the torch hub cache keeps the VGG19 checkpoint."""
        home = Path(self.torch_home).expanduser() if self.torch_home \
            else Path("~/.cache/torch").expanduser()
        return home / "hub" / "checkpoints" / VGG19_FILE

    @classmethod
    def from_settings(cls, settings: Settings, **changes: object) -> ScoringConfig:
        """The config an entry point builds from the process settings."""
        return cls(vgg19_weights=settings.vgg19_weights, torch_home=settings.torch_home,
                   clip_model=settings.clip_model, clip_dir=settings.clip_dir,
                   hf_cache=settings.hf_cache).replace(**changes)

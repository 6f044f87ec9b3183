# SPDX-License-Identifier: GPL-3.0-or-later
"""CLIP image-image cosine similarity (higher is better; 1 for identical images).

The model (``CLIPModel``) and its image preprocessing settings (``CLIPImageProcessor``, the
image half of ``CLIPProcessor``) load from local files only: ``ScoringConfig.clip_dir`` or the
Hugging Face cache entry of ``ScoringConfig.clip_model``. Preprocessing is redone in torch from
the processor's settings (resize the short side to ``size``, centre crop to ``crop_size``,
normalise with ``image_mean``/``image_std``) so batches stay on their device; resizing is
torch's antialiased bicubic rather than PIL's, a small numerical difference.
"""

from __future__ import annotations

import logging
from typing import Any

import torch
import torch.nn.functional as F  # noqa: N812

from matfarm.scoring.config import ScoringConfig
from matfarm.scoring.errors import MetricUnavailableError

log = logging.getLogger(__name__)


def _side(spec: Any, *keys: str) -> int | None:
    for key in keys:
        value = spec.get(key) if isinstance(spec, dict) else getattr(spec, key, None)
        if value:
            return int(value)
    return None


def _load(cfg: ScoringConfig) -> tuple[Any, Any]:
    try:
        from transformers import CLIPImageProcessor, CLIPModel
    except ImportError as err:
        raise MetricUnavailableError("clip", "transformers is not installed "
                                     "(pip install 'matfarm[clip]')") from err
    source = cfg.clip_dir or cfg.clip_model
    try:
        model = CLIPModel.from_pretrained(source, local_files_only=True, cache_dir=cfg.hf_cache)
        processor = CLIPImageProcessor.from_pretrained(source, local_files_only=True,
                                                       cache_dir=cfg.hf_cache)
    except (OSError, ValueError) as err:
        where = f"folder {cfg.clip_dir}" if cfg.clip_dir else \
            f"Hugging Face cache ({cfg.hf_cache or 'default location'}) for {cfg.clip_model}"
        raise MetricUnavailableError("clip", f"no CLIP model files in the {where}; save one "
                                     "there or set MATFARM_CLIP_DIR") from err
    return model, processor


class ClipSimilarity:
    """Cosine similarity of CLIP image embeddings."""

    name = "clip"
    higher_is_better = True

    def __init__(self, cfg: ScoringConfig, model: Any = None, processor: Any = None) -> None:
        """Load the model from local files.

        Args:
            cfg: Where the model lives.
            model: An already built ``CLIPModel`` (with ``processor``); ``None`` loads both.
            processor: Its ``CLIPImageProcessor``.

        Raises:
            MetricUnavailableError: transformers or the model files are absent.
        """
        self.cfg = cfg
        if model is None or processor is None:
            model, processor = _load(cfg)
        self._model = model.eval().requires_grad_(False)
        self._short = _side(processor.size, "shortest_edge", "height") or 224
        crop = processor.crop_size if getattr(processor, "do_center_crop", True) else None
        self._crop = _side(crop, "height", "shortest_edge") if crop is not None else None
        self._mean = torch.tensor(processor.image_mean, dtype=torch.float32).view(1, 3, 1, 1)
        self._std = torch.tensor(processor.image_std, dtype=torch.float32).view(1, 3, 1, 1)
        self._device = torch.device("cpu")

    def _pixels(self, images: torch.Tensor) -> torch.Tensor:
        h, w = images.shape[-2:]
        scale = self._short / min(h, w)
        size = (max(1, round(h * scale)), max(1, round(w * scale)))
        x = F.interpolate(images, size=size, mode="bicubic", antialias=True,
                          align_corners=False).clamp(0, 1)
        if self._crop:
            top, left = max(0, (size[0] - self._crop) // 2), max(0, (size[1] - self._crop) // 2)
            x = x[..., top:top + self._crop, left:left + self._crop]
        return (x - self._mean.to(x)) / self._std.to(x)

    def describe(self, images: torch.Tensor) -> torch.Tensor:
        """Unit-length image embeddings ``[B, E]`` of ``[B, 3, H, W]`` in [0, 1]."""
        if self._device != images.device:
            self._model.to(images.device)
            self._device = images.device
        pixels = self._pixels(images).to(next(self._model.parameters()).dtype)
        pooled = self._model.vision_model(pixel_values=pixels).pooler_output
        return F.normalize(self._model.visual_projection(pooled).float(), dim=-1)

    def compare(self, target: torch.Tensor, candidates: torch.Tensor) -> torch.Tensor:
        """Cosine similarity of each candidate to the target embedding; ``[B]``."""
        return self.describe(candidates) @ target.reshape(-1)

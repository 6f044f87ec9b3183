# SPDX-License-Identifier: GPL-3.0-or-later
"""Turning files, PIL images and tensors into the metrics' input: ``[B, 3, S, S]`` in [0, 1].

The paper scores 512x512 RGB images in [0, 1]. Inputs of another size are centre-cropped to
their largest square (a texture is not stretched) and resized with antialiased bicubic
interpolation, then clamped to [0, 1]. Greyscale is repeated to RGB; alpha is dropped.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F  # noqa: N812
from PIL import Image, UnidentifiedImageError

from matfarm.errors import InputError

ImageLike = torch.Tensor | Image.Image | np.ndarray | str | Path
"""Anything :func:`to_batch` accepts for one image."""


def check_batch(images: torch.Tensor) -> torch.Tensor:
    """Validate a batch for the metric functions.

    Args:
        images: ``[B, 3, H, W]`` (or one ``[3, H, W]`` image), floating point, values in [0, 1].

    Returns:
        The batch as ``[B, 3, H, W]``.

    Raises:
        InputError: Wrong rank, channel count, dtype or value range.
    """
    if images.dim() == 3:
        images = images.unsqueeze(0)
    if images.dim() != 4 or images.shape[1] != 3:
        raise InputError(f"images must be [B, 3, H, W], got {tuple(images.shape)}")
    if not images.is_floating_point():
        raise InputError(f"images must be floating point in [0, 1], got {images.dtype}")
    if images.numel() and (images.min() < -1e-3 or images.max() > 1 + 1e-3):
        raise InputError("image values must lie in [0, 1]")
    return images


def square_resize(images: torch.Tensor, size: int) -> torch.Tensor:
    """Centre-crop to the largest square, then resize to ``size`` x ``size``.

    Args:
        images: ``[B, 3, H, W]`` in [0, 1].
        size: Output side in pixels.

    Returns:
        ``[B, 3, size, size]`` in [0, 1]; the input itself when it already has that shape.
    """
    h, w = images.shape[-2:]
    if h == w == size:
        return images
    side = min(h, w)
    top, left = (h - side) // 2, (w - side) // 2
    images = images[..., top:top + side, left:left + side]
    if side != size:
        images = F.interpolate(images, size=(size, size), mode="bicubic", antialias=True,
                               align_corners=False).clamp(0.0, 1.0)
    return images


def pil_to_tensor(image: Image.Image) -> torch.Tensor:
    """A PIL image as a ``[3, H, W]`` float32 tensor in [0, 1]."""
    if image.mode in ("I;16", "I;16B", "I;16L", "I"):
        grey = np.asarray(image, dtype=np.float32) / 65535.0
        return torch.from_numpy(np.clip(grey, 0.0, 1.0)).unsqueeze(0).repeat(3, 1, 1)
    if image.mode == "F":
        grey = np.clip(np.asarray(image, dtype=np.float32), 0.0, 1.0)
        return torch.from_numpy(grey).unsqueeze(0).repeat(3, 1, 1)
    rgb = np.asarray(image.convert("RGB"), dtype=np.float32) / 255.0
    return torch.from_numpy(rgb.copy()).permute(2, 0, 1)


def load_image(path: str | Path) -> torch.Tensor:
    """Read an image file (any format PIL reads) as ``[3, H, W]`` float32 in [0, 1].

    Raises:
        InputError: The file is missing or not an image.
    """
    try:
        with Image.open(path) as img:
            img.load()
            return pil_to_tensor(img)
    except FileNotFoundError as err:
        raise InputError(f"{path}: no such file") from err
    except (UnidentifiedImageError, OSError) as err:
        raise InputError(f"{path}: not a readable image ({err})") from err


def decode_image(data: bytes) -> torch.Tensor:
    """Encoded image bytes (a render's JPEG, an upload) as ``[3, H, W]`` float32 in [0, 1].

    Raises:
        InputError: The bytes are not an image PIL reads.
    """
    try:
        with Image.open(io.BytesIO(data)) as img:
            img.load()
            return pil_to_tensor(img)
    except (UnidentifiedImageError, OSError) as err:
        raise InputError(f"not a readable image ({err})") from err


def _one(image: ImageLike) -> torch.Tensor:
    if isinstance(image, str | Path):
        return load_image(image)
    if isinstance(image, Image.Image):
        return pil_to_tensor(image)
    if isinstance(image, np.ndarray):
        arr = image.astype(np.float32) / 255.0 if image.dtype == np.uint8 else image
        return torch.from_numpy(np.ascontiguousarray(arr, dtype=np.float32)).permute(2, 0, 1)
    return image


def to_batch(images: ImageLike | Sequence[ImageLike], size: int,
             device: torch.device | str | None = None) -> torch.Tensor:
    """Stack images of any size and kind into a ``[B, 3, size, size]`` float32 batch.

    Args:
        images: A ``[B, 3, H, W]`` or ``[3, H, W]`` tensor, or one or a sequence of tensors,
            PIL images, ``HxWx3`` arrays (uint8 or float in [0, 1]) and file paths.
        size: Side of the output in pixels (see the module docstring for how).
        device: Device of the result; ``None``: that of the first tensor (else CPU).

    Returns:
        The batch, float32, values in [0, 1].
    """
    if isinstance(images, torch.Tensor) and images.dim() == 4:
        parts = [check_batch(images)]
    else:
        items = [images] if isinstance(images, ImageLike) else list(images)
        parts = [check_batch(_one(item)) for item in items]
    if device is None:
        device = parts[0].device if parts else "cpu"
    resized = [square_resize(p.to(device=device, dtype=torch.float32), size) for p in parts]
    return torch.cat(resized) if resized else torch.empty(0, 3, size, size, device=device)

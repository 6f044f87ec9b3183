# SPDX-License-Identifier: GPL-3.0-or-later
"""A job's input, prepared once at the entry point, and what a run hands back besides its
``result.json`` (so that callers need not read back the files it has just written)."""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

from matfarm.errors import InputError

INPUT_SIZE = 512
"""Side of the square the pipeline sees (the paper's render size)."""


def prepare_input(path: Path) -> bytes:
    """The input image centre-cropped to a square and resized to 512x512, as JPEG bytes.

    Raises:
        InputError: The file is missing, not an image, or too small to be a texture.
    """
    from PIL import Image

    from matfarm.scoring.images import load_image, square_resize

    image = load_image(path)
    if min(image.shape[-2:]) < 32:
        raise InputError(f"{path}: image is {image.shape[-1]}x{image.shape[-2]};"
                         " at least 32x32 is needed")
    square = square_resize(image[None], INPUT_SIZE)[0]
    pixels = (square.permute(1, 2, 0).numpy() * 255.0 + 0.5).clip(0, 255).astype("uint8")
    buf = io.BytesIO()
    Image.fromarray(pixels).save(buf, "JPEG", quality=95)
    return buf.getvalue()


@dataclass(frozen=True)
class PreparedInput:
    """An input image as the pipeline sees it, decoded and prepared once."""

    path: Path
    """Where it came from (``result.json``'s ``input``)."""
    jpeg: bytes
    """The 512x512 JPEG (:func:`prepare_input`)."""

    @classmethod
    def of(cls, path: Path) -> PreparedInput:
        """Prepare ``path`` (a bad image raises :class:`InputError` here, before any work)."""
        return cls(Path(path), prepare_input(Path(path)))


@dataclass(frozen=True)
class RunOutputs:
    """The images and program a run produced (also written to its folder)."""

    input_jpeg: bytes
    """The prepared input (``input.jpg``)."""
    selected_jpeg: bytes | None = None
    """The selected candidate's render; ``None`` when no candidate was valid."""
    best_jpeg: bytes | None = None
    """The best render after MCMC (``best.jpg``)."""
    best_program: str | None = None
    """The best material in the named dialect (``best.py``)."""

# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks on an uploaded image before anything is queued: size, format, pixels, integrity."""

from __future__ import annotations

import io
import warnings
from dataclasses import dataclass

from matfarm.errors import InputError

FORMATS = {"JPEG": ".jpg", "PNG": ".png", "WEBP": ".webp", "BMP": ".bmp", "TIFF": ".tif"}


@dataclass(frozen=True)
class UploadLimits:
    """What an upload may be."""

    max_bytes: int = 20 * 2**20
    max_pixels: int = 40_000_000
    min_side: int = 32


def check_image(data: bytes, limits: UploadLimits) -> str:
    """The file suffix for an acceptable image; InputError saying what is wrong otherwise."""
    from PIL import Image

    if not data:
        raise InputError("the image is empty")
    if len(data) > limits.max_bytes:
        raise InputError(f"the image is larger than {limits.max_bytes} bytes")
    with warnings.catch_warnings():
        warnings.simplefilter("error", Image.DecompressionBombWarning)
        try:
            with Image.open(io.BytesIO(data)) as img:  # reads the header only
                fmt, (w, h) = img.format, img.size
                if fmt not in FORMATS:
                    raise InputError(f"image format {fmt} is not accepted (accepted:"
                                     f" {', '.join(FORMATS)})")
                if w * h > limits.max_pixels:
                    raise InputError(f"the image is {w}x{h}; at most {limits.max_pixels}"
                                     " pixels are accepted")
                if min(w, h) < limits.min_side:
                    raise InputError(f"the image is {w}x{h}; at least {limits.min_side}"
                                     f"x{limits.min_side} is needed")
                img.load()  # decodes everything: a truncated file fails here
        except InputError:
            raise
        except (Image.DecompressionBombError, Image.DecompressionBombWarning) as err:
            raise InputError(f"the image is a decompression bomb: {err}") from err
        except Exception as err:
            raise InputError(f"not a readable image ({type(err).__name__}: {err})") from err
    return FORMATS[fmt]

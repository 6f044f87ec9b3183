# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's validity rule and the JPEG clean-up it is measured on.

A program is valid when it executed without error and its 512x512 JPEG is at least 12,000
bytes (decimal): a near-flat image compresses small, so size stands in for "has visible
structure". Blender writes render statistics (render time, dates) into JPEG comment segments;
they change from run to run, so matfarm strips comment segments before the size is measured and
the image is returned. The pixels are untouched. The paper's files carried those ~150-300 bytes,
so its threshold was, in effect, that much lower than ours.
"""

from __future__ import annotations

from dataclasses import dataclass

from matfarm.workers.settings import VALID_MIN_JPEG_BYTES

_COM = 0xFE
_SOS = 0xDA


@dataclass(frozen=True)
class Verdict:
    """Whether a render passes the size rule, and why not."""

    valid: bool
    jpeg_bytes: int
    reason: str = ""


def strip_jpeg_comments(data: bytes) -> bytes:
    """``data`` without its COM segments (everything else byte for byte)."""
    if data[:2] != b"\xff\xd8":
        raise ValueError("not a JPEG")
    out, i = bytearray(data[:2]), 2
    while i + 4 <= len(data):
        if data[i] != 0xFF:
            raise ValueError(f"bad JPEG marker at byte {i}")
        marker = data[i + 1]
        if marker == _SOS:
            out += data[i:]
            return bytes(out)
        length = int.from_bytes(data[i + 2:i + 4], "big")
        if marker != _COM:
            out += data[i:i + 2 + length]
        i += 2 + length
    raise ValueError("JPEG has no image data")


def judge(jpeg: bytes, threshold: int = VALID_MIN_JPEG_BYTES) -> Verdict:
    """The paper's size rule on a (comment-free) JPEG."""
    n = len(jpeg)
    if n >= threshold:
        return Verdict(True, n)
    return Verdict(False, n, f"render is {n} bytes, under the {threshold}-byte validity"
                             " threshold (no visible structure)")

# SPDX-License-Identifier: GPL-3.0-or-later
"""Render a program in Debian's Blender 3.4.1 (the 3.x oracle) and compare images.

Shared by ``tests/oracle/test_fidelity.py`` and ``bench/fidelity_341.py``.
"""

from __future__ import annotations

import io
import shutil
import subprocess
from pathlib import Path

import numpy as np
from PIL import Image

ORACLE_SCRIPT = Path(__file__).with_name("render_blender341.py")


def oracle_binary() -> str | None:
    """Debian's Blender 3.4.x binary (the release closest to the 3.3 API), if installed."""
    path = shutil.which("blender")
    if path is None:
        return None
    out = subprocess.run([path, "--version"], capture_output=True, text=True, timeout=60)
    return path if out.stdout.startswith("Blender 3.4.") else None


def render_oracle(program: Path, out: Path, samples: int = 16, resolution: int = 512,
                  timeout: float = 300) -> bytes:
    """Render ``program`` in Blender 3.4.1 with the studio scene; the JPEG's bytes."""
    got = render_oracle_many([(program, out)], samples, resolution, timeout)[program]
    if isinstance(got, str):
        raise RuntimeError(f"oracle render of {program.name} failed: {got}")
    return got


def render_oracle_many(pairs: list[tuple[Path, Path]], samples: int = 16,
                       resolution: int = 512, timeout: float = 600) -> dict[Path, bytes | str]:
    """Render each ``(program, out)`` in one Blender 3.4.1 process; per program the JPEG's
    bytes, or the error (a string) for a program that failed."""
    binary = oracle_binary()
    if binary is None:
        raise RuntimeError("Debian's Blender 3.4.x is not installed (apt package 'blender')")
    args = [str(x) for pair in pairs for x in pair]
    cmd = [binary, "-b", "--factory-startup", "--python", str(ORACLE_SCRIPT), "--", *args,
           "--samples", str(samples), "--resolution", str(resolution)]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    errors = {}
    for line in res.stdout.splitlines():
        if line.startswith("ORACLE-ERROR: "):
            name, _, why = line[len("ORACLE-ERROR: "):].partition(": ")
            errors[name] = why
    out: dict[Path, bytes | str] = {}
    for program, jpeg in pairs:
        if str(program) in errors:
            out[program] = errors[str(program)]
        elif jpeg.is_file():
            out[program] = jpeg.read_bytes()
        else:
            tail = "\n".join(res.stdout.splitlines()[-8:])
            out[program] = f"no render (exit {res.returncode}): {tail}"
    return out


def pixels(jpeg: bytes) -> np.ndarray:
    """A JPEG's RGB pixels in [0, 1]."""
    return np.asarray(Image.open(io.BytesIO(jpeg)).convert("RGB"), dtype=np.float64) / 255.0


def _box(img: np.ndarray, k: int) -> np.ndarray:
    h, w, c = img.shape
    return img[: h - h % k, : w - w % k].reshape(h // k, k, w // k, k, c).mean(axis=(1, 3))


def compare(a_jpeg: bytes, b_jpeg: bytes) -> dict[str, float]:
    """How alike two renders are.

    ``mae``: mean absolute difference of pixels in [0, 1]; ``mae_8px``: the same after 8x8 box
    averaging (tone and colour without sampling noise); ``corr_8px``: Pearson correlation of the
    8x8-averaged luminance (does the pattern match?); ``mean_rgb_diff``: largest difference of
    the per-channel image means.
    """
    a, b = pixels(a_jpeg), pixels(b_jpeg)
    if a.shape != b.shape:
        raise ValueError(f"image sizes differ: {a.shape} vs {b.shape}")
    sa, sb = _box(a, 8), _box(b, 8)
    la, lb = sa @ [0.2126, 0.7152, 0.0722], sb @ [0.2126, 0.7152, 0.0722]
    if la.std() < 1e-6 or lb.std() < 1e-6:
        corr = 1.0 if abs(la.mean() - lb.mean()) < 0.02 else 0.0
    else:
        corr = float(np.corrcoef(la.ravel(), lb.ravel())[0, 1])
    return {
        "mae": float(np.abs(a - b).mean()),
        "mae_8px": float(np.abs(sa - sb).mean()),
        "corr_8px": corr,
        "mean_rgb_diff": float(np.abs(a.mean(axis=(0, 1)) - b.mean(axis=(0, 1))).max()),
    }

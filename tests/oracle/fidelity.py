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
    """Debian's Blender 3.x binary, if installed."""
    path = shutil.which("blender")
    if path is None:
        return None
    out = subprocess.run([path, "--version"], capture_output=True, text=True, timeout=60)
    return path if out.stdout.startswith("Blender 3.") else None


def render_oracle(program: Path, out: Path, samples: int = 16, resolution: int = 512,
                  timeout: float = 300) -> bytes:
    """Render ``program`` in Blender 3.4.1 with the studio scene; the JPEG's bytes."""
    binary = oracle_binary()
    if binary is None:
        raise RuntimeError("Debian's Blender 3.4.1 is not installed")
    cmd = [binary, "-b", "--factory-startup", "--python", str(ORACLE_SCRIPT), "--",
           str(program), str(out), "--samples", str(samples), "--resolution", str(resolution)]
    res = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    if res.returncode != 0 or not out.is_file():
        tail = "\n".join(res.stdout.splitlines()[-8:])
        raise RuntimeError(f"oracle render of {program.name} failed ({res.returncode}): {tail}")
    return out.read_bytes()


def _pixels(jpeg: bytes) -> np.ndarray:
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
    a, b = _pixels(a_jpeg), _pixels(b_jpeg)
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

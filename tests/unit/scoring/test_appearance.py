# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``appearance`` metric: its formula against an independent float64 computation, and
the properties a person expects of it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from matfarm.scoring import DEFAULT_METRIC, Scorer, ScoringConfig, get_metric
from matfarm.scoring.images import load_image
from matfarm.scoring.swd import random_directions
from tests.unit.scoring.conftest import smooth_noise

PHOTOS = Path(__file__).resolve().parents[3].parent / "shared" / "photos"
SMALL = ScoringConfig(size=128, swd_patches=1024, swd_directions=64)


# --- an independent computation in numpy, float64 --------------------------------------

def _lab(rgb: np.ndarray) -> np.ndarray:
    """sRGB [3, H, W] -> CIELAB, written from the CIE formulas."""
    lin = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
    r, g, b = lin
    x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047
    y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b
    z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883

    def f(t):
        return np.where(t > (6 / 29) ** 3, np.cbrt(t), t * (29 / 6) ** 2 / 3 + 4 / 29)
    return np.stack([116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))])


def _blur(img: np.ndarray, gain: float = 1.0) -> np.ndarray:
    k = np.array([1, 4, 6, 4, 1], dtype=np.float64) / 16 * gain ** 0.5
    p = np.pad(img, ((0, 0), (2, 2), (0, 0)), mode="reflect")
    rows = sum(k[i] * p[:, i:i + img.shape[1], :] for i in range(5))
    p = np.pad(rows, ((0, 0), (0, 0), (2, 2)), mode="reflect")
    return sum(k[i] * p[:, :, i:i + img.shape[2]] for i in range(5))


def _allowed(side: int, margin: int, radius: float) -> list[tuple[int, int]]:
    c = (side - 1) / 2
    half = (margin - 1) / 2
    return [(y, x) for y in range(side - margin + 1) for x in range(side - margin + 1)
            if np.hypot(y + half - c, x + half - c) >= radius * side]


def _sw1(a: np.ndarray, b: np.ndarray, dirs: np.ndarray, trim: float, count: int) -> float:
    """SW1 between the trimmed quantile functions (``count`` levels in [trim, 1 - trim])."""
    def quantiles(points: np.ndarray) -> np.ndarray:
        proj = np.sort(points @ dirs, axis=0)
        n = proj.shape[0]
        at = (trim + (1 - 2 * trim) * (np.arange(count) + 0.5) / count) * n - 0.5
        return np.stack([np.interp(at, np.arange(n), proj[:, k])
                         for k in range(proj.shape[1])], axis=1)
    return float(np.abs(quantiles(a) - quantiles(b)).mean())


def _reference(t: np.ndarray, c: np.ndarray, cfg: ScoringConfig) -> float:
    """The documented formula for a 32 px image (one pyramid level), every position used."""
    out = []
    for img in (t, c):
        lab = _lab(img)
        keep = _allowed(32, 1, cfg.appearance_highlight_radius)
        median = np.median([lab[0, y, x] for y, x in keep])
        lab[0] -= median
        small = _blur(lab)[:, ::2, ::2]
        up = np.zeros_like(lab)
        up[:, ::2, ::2] = small
        band = lab - _blur(up, 4.0)
        pix = np.array([lab[:, y, x] for y, x in keep])
        pat = np.array([band[:, y:y + 5, x:x + 5].reshape(-1)
                        for y, x in _allowed(32, 5, cfg.appearance_highlight_radius)])
        out.append((median, pix, pat))
    like = torch.zeros(1, dtype=torch.float64)
    cdirs = random_directions(3, cfg.appearance_colour_dirs, cfg.seed + 7, like).numpy()
    tdirs = random_directions(75, cfg.swd_directions, cfg.seed + 8, like).numpy()
    (mt, pt, qt), (mc, pc, qc) = out
    q = cfg.appearance_quantiles
    level = (_sw1(pt, pc, cdirs, cfg.appearance_trim, q)
             + cfg.appearance_texture_weight * _sw1(qt, qc, tdirs, cfg.appearance_trim, q))
    excess = max(0.0, abs(mt - mc) - cfg.appearance_lightness_tolerance)
    return level + cfg.appearance_lightness_weight * excess


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_formula_matches_an_independent_float64_computation(seed):
    rng = np.random.default_rng(seed)
    t = np.stack([smooth_noise(rng, 32, 3.0) * s + o for s, o in
                  ((0.6, 0.2), (0.4, 0.1), (0.3, 0.3))])
    c = np.stack([smooth_noise(rng, 32, 5.0) * s + o for s, o in
                  ((0.8, 0.05), (0.5, 0.2), (0.2, 0.1))])
    if seed == 2:  # dark against light: the lightness tolerance is exceeded
        t, c = t * 0.2, 0.6 + 0.4 * c
    cfg = ScoringConfig(size=32, swd_patches=10_000, swd_octave_shift=0,
                        appearance_size=32)
    metric = get_metric("appearance", cfg)
    tt = torch.from_numpy(t).unsqueeze(0)
    cc = torch.from_numpy(c).unsqueeze(0)
    value = metric.compare(metric.describe(tt), cc).item()
    assert value == pytest.approx(_reference(t, c, cfg), rel=1e-6)
    if seed == 2:
        assert value > cfg.appearance_lightness_weight * 5


# --- properties ---------------------------------------------------------------------------

def _material(seed: int, size: int = 128, colour=(0.55, 0.35, 0.2),
              scale: float = 6.0) -> torch.Tensor:
    rng = np.random.default_rng(seed)
    n = smooth_noise(rng, size, scale)
    img = np.stack([np.clip(c * (0.6 + 0.8 * n), 0, 1) for c in colour])
    return torch.from_numpy(img).float()


def test_identical_images_score_zero_and_batches_agree():
    a, b = _material(0), _material(1, colour=(0.2, 0.3, 0.5))
    scorer = Scorer("appearance", a, SMALL)
    assert scorer.score(a).values == (0.0,)
    together = scorer.score([a, b, _material(2)]).values
    alone = [scorer.score(x).values[0] for x in (a, b, _material(2))]
    assert together == tuple(alone)  # bit for bit: a value never depends on its batch
    assert scorer.name == "appearance"


def test_a_colour_shift_scores_worse_monotonically():
    base = _material(3)
    scorer = Scorer("appearance", base, SMALL)
    shifts = [0.0, 0.05, 0.1, 0.2, 0.3]
    shifted = [(base + torch.tensor([s, -s / 2, -s]).view(3, 1, 1)).clamp(0, 1)
               for s in shifts]
    values = scorer.score(shifted).values
    assert values[0] == 0.0
    assert all(b > a for a, b in zip(values, values[1:], strict=False)), values


def test_the_same_texture_in_another_colour_loses_to_the_same_colour():
    """Colour matters: texture-swd normalises it away, appearance must not."""
    target = _material(4, colour=(0.05, 0.05, 0.05))           # black, leather-like
    same_colour_other_sample = _material(5, colour=(0.05, 0.05, 0.05))
    copper = _material(4, colour=(0.6, 0.3, 0.15))             # the same field, copper
    values = Scorer("appearance", target, SMALL).score([same_colour_other_sample,
                                                         copper]).values
    assert values[0] < values[1]


def _highlight(img: torch.Tensor, strength: float) -> torch.Tensor:
    side = img.shape[-1]
    yy, xx = torch.meshgrid(torch.arange(side), torch.arange(side), indexing="ij")
    r = ((yy - side / 2) ** 2 + (xx - side / 2) ** 2).float().sqrt() / side
    return (img + strength * torch.exp(-(r / 0.08) ** 2)).clamp(0, 1)


def test_the_flash_highlight_does_not_dominate():
    texture = _material(6, colour=(0.3, 0.25, 0.2))
    other = _material(7, colour=(0.3, 0.25, 0.2), scale=1.5)   # same colour, other texture
    target = _highlight(texture, 0.3)
    values = Scorer("appearance", target, SMALL).score(
        [_highlight(_material(6, colour=(0.3, 0.25, 0.2)), 0.9), _highlight(other, 0.3)]
    ).values
    assert values[0] < values[1], values


def _photos() -> list[torch.Tensor]:
    files = sorted(PHOTOS.glob("*.png"))
    if len(files) < 12:
        pytest.fail(f"the shared photos are missing from {PHOTOS} (they come with ../shared)")
    return [load_image(p) for p in files]


def test_a_crop_of_a_photo_beats_the_other_materials():
    photos = _photos()
    cfg = ScoringConfig(size=256)
    metric = get_metric("appearance", cfg)
    ends = metric.describe(torch.stack([p[:, -160:, -160:] for p in photos]))
    wins = total = 0
    for i, photo in enumerate(photos):
        d = metric.distance(metric.describe(photo[None, :, :160, :160]), ends).tolist()
        wins += sum(d[i] < v for j, v in enumerate(d) if j != i)
        total += len(d) - 1
    assert wins / total >= 0.85, f"{wins}/{total}"  # 117/132 measured


def test_appearance_is_the_weights_free_default():
    assert DEFAULT_METRIC == "appearance"


def test_the_value_does_not_depend_on_the_thread_count():
    """A scorer in a Ray actor runs with fewer torch threads than one in the driver; a
    resumed job must still end with the same loss, bit for bit."""
    a, b = _material(8), _material(9, colour=(0.3, 0.3, 0.35))
    before = torch.get_num_threads()
    try:
        values = []
        for threads in (1, 2, 3):
            torch.set_num_threads(threads)
            values.append(Scorer("appearance", a, SMALL).score(b).values[0])
    finally:
        torch.set_num_threads(before)
    assert values[0] == values[1] == values[2], values

# SPDX-License-Identifier: GPL-3.0-or-later
"""Sliced Wasserstein metrics: properties on synthetic textures, and the real-photo ranking."""

from __future__ import annotations

import functools
from pathlib import Path

import pytest
import torch

from matfarm.scoring import Scorer, ScoringConfig, get_metric
from matfarm.scoring.images import load_image, to_batch
from matfarm.scoring.swd import (
    laplacian_pyramid,
    normalise_per_channel,
    sliced_distance,
    sorted_projections,
)

PHOTOS = Path(__file__).resolve().parents[3].parent / "shared" / "photos"
SMALL = ScoringConfig(size=128, swd_patches=1024, swd_directions=64)


def _crop(t: torch.Tensor, y: int, x: int, side: int = 128) -> torch.Tensor:
    return t[:, y:y + side, x:x + side]


def test_pyramid_reconstructs_its_input():
    x = torch.rand(2, 3, 64, 64, dtype=torch.float64)
    levels = laplacian_pyramid(x, min_size=16)
    assert [lv.shape[-1] for lv in levels] == [64, 32, 16]
    from matfarm.scoring.swd import _up
    rebuilt = levels[-1]
    for band in reversed(levels[:-1]):
        rebuilt = band + _up(rebuilt, *band.shape[-2:])
    torch.testing.assert_close(rebuilt, x)


def test_sliced_distance_of_shifted_points_in_1d():
    gen = torch.Generator().manual_seed(0)
    pts = torch.linspace(-1, 1, 500, dtype=torch.float64)[torch.randperm(500, generator=gen)]
    pts = pts.view(1, 500, 1)
    d = torch.ones(1, 1, dtype=torch.float64)
    a, b = sorted_projections(pts, d), sorted_projections(pts + 0.25, d)
    assert sliced_distance(a, b).item() == pytest.approx(0.25)
    assert sliced_distance(a, b, power=2).item() == pytest.approx(0.0625)
    half = torch.linspace(-1, 1, 250, dtype=torch.float64).view(1, 250, 1)
    half = sorted_projections(half + 0.25, d)  # unequal counts go through quantiles
    assert sliced_distance(a, half).item() == pytest.approx(0.25, abs=0.01)


def test_normalisation_is_per_set_and_channel():
    x = torch.randn(2, 50, 3 * 49) * torch.tensor([1.0, 5.0]).view(2, 1, 1) + 3
    y = normalise_per_channel(x).reshape(2, 50, 3, 49)
    torch.testing.assert_close(y.mean(dim=(1, 3)), torch.zeros(2, 3), atol=1e-5, rtol=0)
    torch.testing.assert_close(y.std(dim=(1, 3)), torch.ones(2, 3), atol=1e-4, rtol=0)


@pytest.fixture(scope="module")
def vgg_cfg(vgg_file):
    return SMALL.replace(vgg19_weights=str(vgg_file), swd_vgg_points=2048)


@pytest.mark.parametrize("name", ["texture-swd", "swd-pyramid", "swd-vgg19", "style"])
def test_identity_zero_batch_consistent(name, textures, vgg_cfg):
    cfg = vgg_cfg.replace(size=64)
    metric = get_metric(name, cfg)
    target = _crop(textures["grain"], 0, 0, 64)
    scorer = Scorer(metric, target, cfg)
    assert scorer.score(target).values == (0.0,)
    cands = [_crop(t, 40, 60, 64) for t in textures.values()]
    together = scorer.score(cands)
    alone = [scorer.score(c).values[0] for c in cands]
    assert together.values == pytest.approx(alone, rel=1e-5, abs=1e-9)
    assert together.name == name


@pytest.mark.parametrize("name", ["texture-swd", "swd-pyramid", "swd-vgg19"])
@pytest.mark.parametrize("kind", ["blobs", "grain", "stripes", "cells"])
def test_shifted_crop_beats_other_textures(name, kind, textures, vgg_cfg):
    target = _crop(textures[kind], 0, 0)
    same = [_crop(textures[kind], 150, 170), _crop(textures[kind], 37, 190)]
    others = [_crop(t, 0, 0) for k, t in textures.items() if k != kind]
    values = Scorer(name, target, vgg_cfg).score(same + others).values
    assert max(values[:2]) < min(values[2:]), values


def test_resized_crop_is_accepted(textures):
    """Candidates of other sizes are centre-cropped and resized to the target's size."""
    scorer = Scorer("texture-swd", _crop(textures["stripes"], 0, 0, 256), SMALL)
    result = scorer.score([textures["stripes"][:, :200, :300], textures["cells"]])
    assert result.best() == 0


def test_swd_says_which_features(vgg_cfg, tmp_path):
    assert get_metric("swd", vgg_cfg).name == "swd-vgg19"
    assert get_metric("swd", SMALL.replace(torch_home=str(tmp_path))).name == "swd-pyramid"


def test_deterministic_across_scorers(textures):
    a = Scorer("texture-swd", textures["blobs"], SMALL).score(textures["cells"]).values
    b = Scorer("texture-swd", textures["blobs"], SMALL).score(textures["cells"]).values
    assert a == b


@pytest.mark.gpu
@pytest.mark.skipif(not torch.cuda.is_available(), reason="no CUDA device")
def test_cuda_matches_cpu(textures):
    cpu = Scorer("texture-swd", textures["blobs"], SMALL).score(textures["grain"]).values[0]
    gpu = Scorer("texture-swd", textures["blobs"], SMALL.replace(device="cuda")) \
        .score(textures["grain"]).values[0]
    assert gpu == pytest.approx(cpu, rel=1e-3)


_CROPS: dict[tuple[int, int, str], torch.Tensor] = {}


def _start_crop(photo: torch.Tensor, side: int) -> torch.Tensor:
    return _CROPS.setdefault((id(photo), side, "start"), photo[:, :side, :side])


def _end_crop(photo: torch.Tensor, side: int) -> torch.Tensor:
    return _CROPS.setdefault((id(photo), side, "end"), photo[:, -side:, -side:])


@functools.cache
def _photos() -> list[torch.Tensor]:
    files = sorted(PHOTOS.glob("*.png"))
    if len(files) < 12:
        pytest.fail(f"the shared photos are missing from {PHOTOS} (they come with ../shared)")
    return [load_image(p) for p in files]


@pytest.mark.parametrize("protocol", ["same-size-crops", "photo-vs-half-crop"])
def test_real_photo_crops_prefer_their_own_photo(protocol):
    """A crop of photo i must score closer to photo i than to the other photos.

    ``same-size-crops``: target = top-left 5/8 crop, candidates = bottom-right 5/8 crops of
    every photo. ``photo-vs-half-crop``: target = whole photo, candidates = a half-size crop of
    it (twice the texture scale once resized) and the other whole photos. Run at 256 px (the
    photos' size) to stay fast; bench/metrics.py reports the 512 px numbers.
    """
    photos = _photos()
    metric = get_metric("texture-swd", ScoringConfig(size=256))
    cache: dict[int, tuple[torch.Tensor, object]] = {}

    def describe(image: torch.Tensor) -> object:  # each distinct crop is described once
        # the image is kept in the cache so its id cannot be reused by another tensor
        if id(image) not in cache:
            cache[id(image)] = (image, metric.describe(to_batch(image, 256)))
        return cache[id(image)][1]

    wins = total = 0
    for i in range(len(photos)):
        target, cands = _protocol(protocol, photos, i)
        values = [metric.distance(describe(target), describe(c)).item() for c in cands]
        wins += sum(values[0] < v for v in values[1:])
        total += len(values) - 1
    assert wins / total >= 0.9, f"{wins}/{total}"


def _protocol(name: str, photos: list[torch.Tensor], i: int
              ) -> tuple[torch.Tensor, list[torch.Tensor]]:
    photo = photos[i]
    h, w = photo.shape[-2:]
    if name == "same-size-crops":
        side = min(h, w) * 5 // 8
        ends = [_end_crop(p, side) for p in photos]
        return _start_crop(photo, side), [ends[i]] + [e for j, e in enumerate(ends) if j != i]
    half = min(h, w) // 2
    y, x = (h - half) * (i % 3) // 2, (w - half) * (i // 3 % 3) // 2
    others = [p for j, p in enumerate(photos) if j != i]
    return photo, [photo[:, y:y + half, x:x + half]] + others


def test_the_fast_row_sort_gives_torch_sorts_values():
    from matfarm.scoring.swd import sort_rows_f32, sorted_projections

    gen = torch.Generator().manual_seed(4)
    values = torch.randn(3, 17, 257, generator=gen)
    values[0, 0, :8] = torch.tensor([0.0, -0.0, float("inf"), -float("inf"), 1e-40, -1e-40,
                                     3.0, 3.0])
    values[1] = values[1].round()  # many ties
    want = torch.sort(values, dim=-1).values
    got = sort_rows_f32(values)
    assert torch.equal(got, want) and got.is_contiguous()  # (-0.0 == 0.0)
    points, dirs = torch.randn(2, 300, 12, generator=gen), torch.randn(12, 5, generator=gen)
    plain = torch.sort((points @ dirs).transpose(1, 2), dim=-1).values
    laid_out = sorted_projections(points, dirs)
    assert torch.equal(laid_out, plain) and laid_out.stride() == plain.stride()
    assert torch.equal(sorted_projections(points.double(), dirs.double()),
                       torch.sort((points.double() @ dirs.double()).transpose(1, 2),
                                  dim=-1).values)

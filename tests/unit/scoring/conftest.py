# SPDX-License-Identifier: GPL-3.0-or-later
"""Fixtures for the scoring tests: a random VGG19 checkpoint and synthetic textures."""

from __future__ import annotations

import numpy as np
import pytest
import torch

# torchvision's vgg19 "E" configuration, written out independently of matfarm.scoring.vgg.
VGG19_CFG = [64, 64, "M", 128, 128, "M", 256, 256, 256, 256, "M",
             512, 512, 512, 512, "M", 512, 512, 512, 512, "M"]


def vgg19_conv_shapes() -> dict[int, tuple[int, int]]:
    """features index of each conv -> (out, in) channels, torchvision's numbering."""
    shapes, index, cin = {}, 0, 3
    for v in VGG19_CFG:
        if v == "M":
            index += 1
        else:
            shapes[index] = (v, cin)
            cin, index = v, index + 2
    return shapes


def random_vgg19_state(seed: int = 0) -> dict[str, torch.Tensor]:
    """A torchvision-format VGG19 state dict with He-scaled random weights (plus a classifier)."""
    gen = torch.Generator().manual_seed(seed)
    state = {}
    for index, (cout, cin) in vgg19_conv_shapes().items():
        std = (2.0 / (9 * cin)) ** 0.5
        state[f"features.{index}.weight"] = torch.randn(cout, cin, 3, 3, generator=gen) * std
        state[f"features.{index}.bias"] = torch.randn(cout, generator=gen) * 0.01
    state["classifier.0.weight"] = torch.zeros(4, 4)  # stand-in: the loader must ignore it
    return state


@pytest.fixture(scope="session")
def vgg_file(tmp_path_factory):
    """Path of a random VGG19 checkpoint in torchvision's file format."""
    path = tmp_path_factory.mktemp("weights") / "vgg19-dcbb9e9d.pth"
    torch.save(random_vgg19_state(), path)
    return path


def smooth_noise(rng: np.random.Generator, size: int, scale: float) -> np.ndarray:
    """Isotropic band-limited noise in [0, 1] (FFT filtered), periodic."""
    f = np.fft.fftfreq(size)
    radius = np.sqrt(f[:, None] ** 2 + f[None, :] ** 2)
    spectrum = np.exp(-((radius * scale) ** 2)) * (radius > 0)
    field = np.fft.ifft2(np.fft.fft2(rng.standard_normal((size, size))) * spectrum).real
    field = (field - field.mean()) / (field.std() + 1e-12)
    return 1 / (1 + np.exp(-1.5 * field))


def texture(kind: str, size: int = 320, seed: int = 0) -> torch.Tensor:
    """A ``[3, size, size]`` synthetic texture in [0, 1]; kinds: blobs, grain, stripes, cells."""
    rng = np.random.default_rng(seed)
    yy, xx = np.mgrid[0:size, 0:size].astype(np.float64)
    if kind == "blobs":  # soft, large, warm
        g = smooth_noise(rng, size, 24.0)
        rgb = np.stack([0.35 + 0.5 * g, 0.25 + 0.35 * g, 0.15 + 0.2 * g])
    elif kind == "grain":  # fine, grey
        g = smooth_noise(rng, size, 2.0)
        rgb = np.stack([0.3 + 0.4 * g] * 3)
    elif kind == "stripes":  # oriented, blue
        n = smooth_noise(rng, size, 6.0)
        s = 0.5 + 0.5 * np.sin(2 * np.pi * (xx + 0.5 * yy) / 11.0 + 2.0 * n)
        rgb = np.stack([0.1 + 0.3 * s, 0.2 + 0.3 * s, 0.4 + 0.5 * s])
    elif kind == "cells":  # dots on a light ground
        s = ((np.sin(2 * np.pi * xx / 16) * np.sin(2 * np.pi * yy / 16)) > 0.6).astype(float)
        s = 0.7 * s + 0.3 * smooth_noise(rng, size, 3.0)
        rgb = np.stack([0.8 - 0.5 * s, 0.8 - 0.45 * s, 0.75 - 0.4 * s])
    else:
        raise ValueError(kind)
    return torch.from_numpy(np.clip(rgb, 0, 1)).float()


@pytest.fixture(scope="session")
def textures():
    """Four distinct synthetic textures, 320 px, keyed by kind."""
    return {k: texture(k, seed=i) for i, k in enumerate(("blobs", "grain", "stripes", "cells"))}

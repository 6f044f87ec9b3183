# SPDX-License-Identifier: GPL-3.0-or-later
"""Turning files and arrays into metric inputs."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from PIL import Image

from matfarm.errors import InputError
from matfarm.scoring.images import check_batch, load_image, square_resize, to_batch


def test_files_of_common_formats_load_as_rgb(tmp_path):
    rgb = (np.random.default_rng(0).random((40, 60, 3)) * 255).astype(np.uint8)
    for ext in ("png", "jpg", "bmp", "webp", "tiff"):
        Image.fromarray(rgb).save(tmp_path / f"a.{ext}")
        x = load_image(tmp_path / f"a.{ext}")
        assert x.shape == (3, 40, 60) and x.dtype == torch.float32
        assert 0 <= x.min() and x.max() <= 1
    Image.fromarray(rgb[..., 0]).save(tmp_path / "grey.png")
    assert load_image(tmp_path / "grey.png").shape == (3, 40, 60)
    Image.fromarray(np.dstack([rgb, rgb[..., :1]])).save(tmp_path / "alpha.png")
    assert load_image(tmp_path / "alpha.png").shape == (3, 40, 60)


def test_batch_is_centre_cropped_square_then_resized(tmp_path):
    wide = torch.zeros(3, 100, 300)
    wide[:, :, 100:200] = 1.0  # the centre square is white
    out = to_batch([wide, Image.new("RGB", (20, 20), (255, 0, 0))], 64)
    assert out.shape == (2, 3, 64, 64)
    assert out[0].min() > 0.99
    torch.testing.assert_close(out[1, 0], torch.ones(64, 64))
    same = torch.rand(1, 3, 64, 64)
    assert square_resize(same, 64) is same


def test_bad_inputs_raise_input_error(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        load_image(tmp_path / "missing.png")
    (tmp_path / "junk.png").write_bytes(b"not an image")
    with pytest.raises(InputError, match="not a readable image"):
        load_image(tmp_path / "junk.png")
    with pytest.raises(InputError):
        check_batch(torch.rand(2, 4, 8, 8))
    with pytest.raises(InputError):
        check_batch(torch.full((1, 3, 8, 8), 2.0))
    with pytest.raises(InputError):
        check_batch(torch.zeros(1, 3, 8, 8, dtype=torch.uint8))

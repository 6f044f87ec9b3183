# SPDX-License-Identifier: GPL-3.0-or-later
"""A job's input is prepared once (jobs/inputs.py)."""

from __future__ import annotations

import io
from pathlib import Path

import pytest
from PIL import Image

from matfarm.errors import InputError
from matfarm.jobs.inputs import INPUT_SIZE, PreparedInput

ROOT = Path(__file__).resolve().parents[2]


def test_an_image_is_prepared_to_the_pipeline_square(tmp_path):
    wide = tmp_path / "wide.png"
    Image.new("RGB", (900, 300), (200, 40, 10)).save(wide)
    prepared = PreparedInput.of(wide)
    assert prepared.path == wide
    with Image.open(io.BytesIO(prepared.jpeg)) as img:
        assert img.format == "JPEG" and img.size == (INPUT_SIZE, INPUT_SIZE)
        r, g, b = img.convert("RGB").getpixel((256, 256))
    assert abs(r - 200) < 6 and abs(g - 40) < 6 and abs(b - 10) < 6
    # the same file prepares to the same bytes (a resumed job sees the same input)
    assert PreparedInput.of(wide).jpeg == prepared.jpeg


@pytest.mark.parametrize("content, why", [(None, "no such"), (b"not an image", "image"),
                                          ("tiny", "at least 32x32")])
def test_a_bad_input_fails_before_any_work(tmp_path, content, why):
    path = tmp_path / "in.png"
    if content == "tiny":
        Image.new("RGB", (20, 20)).save(path)
    elif content is not None:
        path.write_bytes(content)
    with pytest.raises(InputError, match=why):
        PreparedInput.of(path)

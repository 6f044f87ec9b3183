# SPDX-License-Identifier: GPL-3.0-or-later
"""The descriptor store: stored descriptors give the very same losses, are read instead of
recomputed, and a damaged or unwritable store never fails scoring."""

from __future__ import annotations

import concurrent.futures
import io

import numpy as np
import pytest
from PIL import Image

from matfarm.actors.scorer import LocalScorer
from matfarm.scoring import ScoringConfig
from matfarm.scoring.descriptors import fingerprint, storable
from tests.unit.scoring.conftest import smooth_noise

CFG = ScoringConfig(size=128, swd_patches=1024, swd_directions=64)


def _jpeg(seed: int, colour=(0.55, 0.35, 0.2)) -> bytes:
    rng = np.random.default_rng(seed)
    n = smooth_noise(rng, 128, 6.0)
    img = np.stack([np.clip(c * (0.6 + 0.8 * n), 0, 1) for c in colour], axis=-1)
    buf = io.BytesIO()
    Image.fromarray((img * 255).astype("uint8")).save(buf, "JPEG", quality=90)
    return buf.getvalue()


@pytest.fixture
def scorer():
    return LocalScorer("appearance", _jpeg(0), CFG)


def _count_describes(scorer, monkeypatch) -> list[int]:
    calls = [0]
    real = scorer.scorer.metric.describe

    def counting(images):
        calls[0] += 1
        return real(images)
    monkeypatch.setattr(scorer.scorer.metric, "describe", counting)
    return calls


def test_stored_descriptors_give_the_same_losses_and_are_not_recomputed(
        scorer, tmp_path, monkeypatch):
    images = [_jpeg(1), _jpeg(2, (0.1, 0.2, 0.5)), _jpeg(3, (0.8, 0.8, 0.75))]
    plain = scorer.losses_now(images)
    calls = _count_describes(scorer, monkeypatch)
    first = scorer.losses_now(images, str(tmp_path))
    assert calls[0] == 3
    assert len(list(tmp_path.glob("appearance-*/*.pt"))) == 3
    again = scorer.losses_now(images, str(tmp_path))
    assert calls[0] == 3  # read back, not described again
    assert plain == first == again  # bit for bit
    other = LocalScorer("appearance", _jpeg(2, (0.1, 0.2, 0.5)), CFG)
    assert other.losses_now(images, str(tmp_path)) == other.losses_now(images)


def test_a_damaged_file_is_described_again(scorer, tmp_path):
    images = [_jpeg(4)]
    want = scorer.losses_now(images, str(tmp_path))
    (path,) = tmp_path.glob("appearance-*/*.pt")
    path.write_bytes(b"not a descriptor")
    assert scorer.losses_now(images, str(tmp_path)) == want
    assert path.read_bytes() != b"not a descriptor"  # stored again, whole


def test_an_unwritable_store_still_scores(scorer, tmp_path):
    blocked = tmp_path / "file"
    blocked.write_text("a file where the store's folder would go")
    images = [_jpeg(5), _jpeg(6)]
    assert scorer.losses_now(images, str(blocked)) == scorer.losses_now(images)


def test_the_folder_changes_with_anything_a_descriptor_depends_on():
    base = fingerprint("appearance", CFG)
    assert fingerprint("appearance", CFG.replace(device="cpu", batch_size=2)) == base
    for change in ({"appearance_quantiles": 64}, {"seed": 1}, {"size": 256},
                   {"appearance_trim": 0.05}):
        assert fingerprint("appearance", CFG.replace(**change)) != base, change
    assert fingerprint("texture-swd", CFG) != base


def test_metrics_without_a_split_are_scored_as_usual(tmp_path):
    target = _jpeg(7)
    swd = LocalScorer("texture-swd", target, CFG)
    assert not storable(swd.scorer.metric)
    assert swd.losses_now([_jpeg(8)], str(tmp_path)) == swd.losses_now([_jpeg(8)])
    assert not any(tmp_path.iterdir())


def test_scorers_filling_one_store_at_once_describe_each_image_once(tmp_path, monkeypatch):
    """The concurrent items of a batch on a fresh machine: each scorer has its own target,
    they fill one store at the same time, and only one of them describes the images."""
    images = [_jpeg(10 + i) for i in range(6)]
    scorers = [LocalScorer("appearance", _jpeg(20 + i), CFG) for i in range(3)]
    calls = [0]
    for s in scorers:
        real = s.scorer.metric.describe

        def counting(batch, real=real):
            calls[0] += 1
            return real(batch)
        monkeypatch.setattr(s.scorer.metric, "describe", counting)
    with concurrent.futures.ThreadPoolExecutor(3) as pool:
        stored = list(pool.map(lambda s: s.losses_now(images, str(tmp_path)), scorers))
    assert calls[0] == len(images)
    assert stored == [s.losses_now(images) for s in scorers]  # bit for bit

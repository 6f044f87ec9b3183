# SPDX-License-Identifier: GPL-3.0-or-later
"""CLIP similarity with a tiny randomly initialised model saved to a temporary folder."""

from __future__ import annotations

import pytest

from matfarm.scoring import MetricUnavailableError, Scorer, ScoringConfig, availability, get_metric

transformers = pytest.importorskip("transformers")


@pytest.fixture(scope="module")
def clip_dir(tmp_path_factory):
    path = tmp_path_factory.mktemp("tiny-clip")
    small = dict(hidden_size=32, intermediate_size=37, num_attention_heads=4,
                 num_hidden_layers=2)
    config = transformers.CLIPConfig(
        text_config=dict(small, vocab_size=99, bos_token_id=0, eos_token_id=2, pad_token_id=1),
        vision_config=dict(small, image_size=32, patch_size=8), projection_dim=16)
    transformers.CLIPModel(config).save_pretrained(path)
    transformers.CLIPImageProcessor(size={"shortest_edge": 32},
                                    crop_size={"height": 32, "width": 32}).save_pretrained(path)
    return path


def test_identity_is_one_and_batch_equals_single(clip_dir, textures):
    cfg = ScoringConfig(clip_dir=str(clip_dir), size=64)
    scorer = Scorer("clip", textures["blobs"], cfg)
    assert scorer.name == "clip"
    assert scorer.score(textures["blobs"]).values[0] == pytest.approx(1.0, abs=1e-5)
    cands = list(textures.values())
    together = scorer.score(cands)
    assert together.higher_is_better
    assert together.values == pytest.approx([scorer.score(c).values[0] for c in cands],
                                            abs=1e-5)
    assert all(-1.0 - 1e-6 <= v <= 1.0 + 1e-6 for v in together.values)


def test_missing_folder_is_not_available(tmp_path):
    cfg = ScoringConfig(clip_dir=str(tmp_path / "absent"))
    with pytest.raises(MetricUnavailableError, match="absent"):
        get_metric("clip", cfg)
    status = availability("clip", cfg)
    assert not status.available and "absent" in status.reason


def test_missing_hub_cache_entry_is_not_available(tmp_path):
    status = availability("clip", ScoringConfig(hf_cache=str(tmp_path)))
    assert not status.available
    assert "openai/clip-vit-base-patch32" in status.reason

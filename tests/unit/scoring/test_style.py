# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's style loss: formula against an independent float64 computation, and the loader."""

from __future__ import annotations

import pytest
import torch
import torch.nn.functional as F  # noqa: N812

from matfarm.scoring import (
    Scorer,
    ScoringConfig,
    WeightsFormatError,
    WeightsNotFoundError,
    get_metric,
)
from matfarm.scoring.style import StyleLoss
from matfarm.scoring.vgg import LAYERS, load_vgg19
from matfarm.settings import load_settings

from .conftest import VGG19_CFG, random_vgg19_state


def reference_style(pred: torch.Tensor, target: torch.Tensor, state: dict) -> torch.Tensor:
    """The paper's formula written out in float64, straight from the checkpoint tensors."""
    mean = torch.tensor([0.485, 0.456, 0.406], dtype=torch.float64).view(1, 3, 1, 1)
    std = torch.tensor([0.229, 0.224, 0.225], dtype=torch.float64).view(1, 3, 1, 1)

    def descriptor(img):
        x = (img.double() - mean) / std
        index, grams = 0, []
        for v in VGG19_CFG:
            if v == "M":
                x = F.avg_pool2d(x, 2)
                c, hw = x.shape[1], x.shape[2] * x.shape[3]
                f = x[0].reshape(c, hw)
                grams.append((f @ f.T / hw).flatten())
                index += 1
            else:
                w = state[f"features.{index}.weight"].double()
                b = state[f"features.{index}.bias"].double()
                x = torch.relu(F.conv2d(x, w, b, padding=1))
                index += 2
        return torch.cat(grams)

    d = (descriptor(pred) - descriptor(target)).abs().mean()
    colour = (F.avg_pool2d(pred.double(), 32) - F.avg_pool2d(target.double(), 32)).abs().mean()
    return d + 0.1 * colour


@pytest.fixture(scope="module")
def cfg(vgg_file):
    return ScoringConfig(vgg19_weights=str(vgg_file), size=64)


@pytest.fixture(scope="module")
def style(cfg):
    return get_metric("style", cfg)


def test_layer_numbering_is_torchvision():
    assert [LAYERS[f"pool{i}"] for i in range(1, 6)] == [4, 9, 18, 27, 36]
    assert LAYERS["relu1_1"] == 1 and LAYERS["conv5_4"] == 34


def test_formula_matches_float64(style, cfg, vgg_file):
    state = torch.load(vgg_file, weights_only=True)
    gen = torch.Generator().manual_seed(3)
    target = torch.rand(1, 3, 64, 64, generator=gen)
    preds = torch.rand(3, 3, 64, 64, generator=gen) * 0.8 + 0.1
    got = Scorer(style, target, cfg).score_tensor(preds).double()
    want = torch.stack([reference_style(p[None], target, state) for p in preds])
    torch.testing.assert_close(got, want, rtol=1e-4, atol=1e-7)


def test_descriptor_length_at_512(style):
    d = style.describe(torch.full((1, 3, 512, 512), 0.5))
    assert d.grams.shape == (1, 610304)
    assert d.colour.shape == (1, 768)


def test_identity_is_zero_and_batch_equals_one_by_one(style, cfg, textures):
    target = textures["blobs"][None, :, :64, :64]
    batch = torch.stack([t[:, 10:74, 20:84] for t in textures.values()])
    scorer = Scorer(style, target, cfg)
    assert scorer.score_tensor(target).item() == 0.0
    together = scorer.score_tensor(batch)
    alone = torch.cat([scorer.score_tensor(b[None]) for b in batch])
    torch.testing.assert_close(together, alone, rtol=1e-5, atol=1e-8)


def test_same_texture_closer_than_different(vgg_file, textures):
    cfg = ScoringConfig(vgg19_weights=str(vgg_file), size=128)
    target = textures["stripes"][:, :128, :128]
    result = Scorer("style", target, cfg).score(
        [textures["stripes"][:, 150:278, 100:228]] + [t[:, :128, :128]
                                                      for k, t in textures.items()
                                                      if k != "stripes"])
    assert result.name == "style"
    assert result.best() == 0


def test_missing_explicit_file_names_it(tmp_path):
    missing = tmp_path / "nowhere" / "vgg19.pth"
    with pytest.raises(WeightsNotFoundError, match="nowhere") as err:
        StyleLoss(ScoringConfig(vgg19_weights=str(missing)))
    assert "vgg19-dcbb9e9d.pth" in str(err.value)


def test_missing_hub_file_says_where_it_goes(tmp_path):
    with pytest.raises(WeightsNotFoundError) as err:
        get_metric("style", ScoringConfig(torch_home=str(tmp_path)))
    assert str(tmp_path / "hub" / "checkpoints" / "vgg19-dcbb9e9d.pth") in str(err.value)
    assert "MATFARM_VGG19_WEIGHTS" in str(err.value)


def test_found_in_torch_hub_cache(tmp_path, vgg_file):
    hub = tmp_path / "hub" / "checkpoints"
    hub.mkdir(parents=True)
    (hub / "vgg19-dcbb9e9d.pth").symlink_to(vgg_file)
    net = load_vgg19(ScoringConfig(torch_home=str(tmp_path)))
    assert net.features[0].weight.shape == (64, 3, 3, 3)


def test_settings_reach_the_config(tmp_path, vgg_file):
    settings = load_settings({"MATFARM_VGG19_WEIGHTS": str(vgg_file),
                              "XDG_CACHE_HOME": str(tmp_path)})
    cfg = ScoringConfig.from_settings(settings)
    assert cfg.vgg19_weights == str(vgg_file)
    assert cfg.vgg19_hub_path == tmp_path / "torch" / "hub" / "checkpoints" / \
        "vgg19-dcbb9e9d.pth"


@pytest.mark.parametrize("change", ["wrong_keys", "wrong_shape", "not_a_checkpoint"])
def test_bad_checkpoints_are_rejected(tmp_path, change):
    path = tmp_path / "vgg19-dcbb9e9d.pth"
    if change == "not_a_checkpoint":
        path.write_bytes(b"this is not a checkpoint")
    else:
        state = random_vgg19_state()
        if change == "wrong_keys":
            state = {k.replace("features.", "layer."): v for k, v in state.items()}
        else:
            state["features.10.weight"] = torch.zeros(256, 64, 3, 3)
        torch.save(state, path)
    with pytest.raises(WeightsFormatError):
        get_metric("style", ScoringConfig(vgg19_weights=str(path)))

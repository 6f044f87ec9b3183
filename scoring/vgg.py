# SPDX-License-Identifier: GPL-3.0-or-later
"""VGG19's convolutional stack, defined here, loading torchvision's ImageNet checkpoint.

The layers follow torchvision's ``vgg19().features`` numbering exactly (configuration "E":
16 3x3 convolutions, each followed by a ReLU, and a pool after each block), so the keys
``features.N.weight`` / ``features.N.bias`` of ``vgg19-dcbb9e9d.pth`` load unchanged. As in the
paper's texture descriptor, every max-pool is a 2x2 average pool (stride 2), and the input is
normalised with the ImageNet mean and standard deviation inside the module.
"""

from __future__ import annotations

import copy
import logging
from collections.abc import Mapping, Sequence
from pathlib import Path

import torch
from torch import nn

from matfarm.scoring.config import VGG19_FILE, ScoringConfig
from matfarm.scoring.errors import WeightsFormatError, WeightsNotFoundError

log = logging.getLogger(__name__)

LAYOUT: tuple[int | str, ...] = (64, 64, "P", 128, 128, "P", 256, 256, 256, 256, "P",
                                 512, 512, 512, 512, "P", 512, 512, 512, 512, "P")
"""Output channels of each convolution; ``"P"`` marks a pool."""
IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


def _layer_names() -> dict[str, int]:
    names: dict[str, int] = {}
    index, block, conv = 0, 1, 1
    for item in LAYOUT:
        if item == "P":
            names[f"pool{block}"] = index
            index, block, conv = index + 1, block + 1, 1
        else:
            names[f"conv{block}_{conv}"] = index
            names[f"relu{block}_{conv}"] = index + 1
            index, conv = index + 2, conv + 1
    return names


LAYERS: dict[str, int] = _layer_names()
"""Layer name (``conv3_2``, ``relu4_1``, ``pool5``...) -> index in the ``features`` stack."""
POOL_LAYERS = ("pool1", "pool2", "pool3", "pool4", "pool5")
"""The paper's style-loss taps (indices 4, 9, 18, 27 and the stack's output, 36)."""


def build_features() -> nn.Sequential:
    """The 37-module stack with randomly initialised convolutions."""
    modules: list[nn.Module] = []
    channels = 3
    for item in LAYOUT:
        if item == "P":
            modules.append(nn.AvgPool2d(kernel_size=2, stride=2))
        else:
            modules += [nn.Conv2d(channels, int(item), kernel_size=3, padding=1), nn.ReLU()]
            channels = int(item)
    return nn.Sequential(*modules)


def expected_shapes() -> dict[str, tuple[int, ...]]:
    """Checkpoint key (``features.N.weight``) -> tensor shape, for every parameter."""
    return {f"features.{k}": tuple(v.shape) for k, v in build_features().state_dict().items()}


def find_weights(cfg: ScoringConfig) -> Path:
    """The VGG19 checkpoint file that ``cfg`` points at.

    Raises:
        WeightsNotFoundError: No file there; the message names the file and where it goes.
    """
    if cfg.vgg19_weights:
        path = Path(cfg.vgg19_weights).expanduser()
        if path.is_file():
            return path
        raise WeightsNotFoundError("style", (
            f"VGG19 weights file {path} (from MATFARM_VGG19_WEIGHTS / vgg19_weights) does not "
            f"exist; it must be torchvision's VGG19_Weights.IMAGENET1K_V1 checkpoint "
            f"{VGG19_FILE}"))
    path = cfg.vgg19_hub_path
    if path.is_file():
        return path
    raise WeightsNotFoundError("style", (
        f"VGG19 weights not found: put torchvision's VGG19_Weights.IMAGENET1K_V1 checkpoint "
        f"{VGG19_FILE} at {path} (the torch hub cache, under TORCH_HOME) or point "
        f"MATFARM_VGG19_WEIGHTS at the file"))


def _read_checkpoint(path: Path) -> Mapping[str, object]:
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # noqa: BLE001 - a corrupt file can raise anything while unpickling
        raise WeightsFormatError(f"{path}: not a torch checkpoint ({err})") from err
    if isinstance(state, Mapping) and isinstance(state.get("state_dict"), Mapping):
        state = state["state_dict"]
    if not isinstance(state, Mapping):
        raise WeightsFormatError(f"{path}: expected a state dict, got {type(state).__name__}")
    return state


def features_state_dict(state: Mapping[str, object], source: str = "checkpoint"
                        ) -> dict[str, torch.Tensor]:
    """The ``features`` part of a torchvision VGG19 state dict, keyed for :func:`build_features`.

    Args:
        state: The whole checkpoint (``features.*`` and ``classifier.*`` keys); keys without
            the ``features.`` prefix are accepted too.
        source: Named in error messages.

    Raises:
        WeightsFormatError: Keys missing or shapes that are not VGG19's.
    """
    expected = expected_shapes()
    prefixed = any(str(k).startswith("features.") for k in state)
    out: dict[str, torch.Tensor] = {}
    missing, wrong = [], []
    for key, shape in expected.items():
        value = state.get(key if prefixed else key.removeprefix("features."))
        if not isinstance(value, torch.Tensor):
            missing.append(key)
        elif tuple(value.shape) != shape:
            wrong.append(f"{key} {tuple(value.shape)} != {shape}")
        else:
            out[key.removeprefix("features.")] = value.float()
    if missing or wrong:
        detail = (f"missing {missing[:4]}{'...' if len(missing) > 4 else ''}" if missing
                  else f"wrong shapes {wrong[:3]}")
        raise WeightsFormatError(
            f"{source} is not a torchvision VGG19 checkpoint (features.N.weight/bias): {detail}")
    return out


class VGG19Features(nn.Module):
    """The average-pooled VGG19 stack with ImageNet normalisation, returning tapped layers."""

    def __init__(self, state: Mapping[str, torch.Tensor] | None = None) -> None:
        """Build the stack.

        Args:
            state: Parameters keyed ``N.weight`` / ``N.bias`` (see :func:`features_state_dict`);
                ``None`` leaves the random initialisation (tests only).
        """
        super().__init__()
        self.features = build_features()
        if state is not None:
            self.features.load_state_dict(state)
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1))
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1))
        self.requires_grad_(False)
        self.eval()

    def forward(self, images: torch.Tensor, taps: Sequence[str] = POOL_LAYERS
                ) -> list[torch.Tensor]:
        """Outputs of the named layers.

        Args:
            images: ``[B, 3, H, W]`` RGB in [0, 1].
            taps: Layer names from :data:`LAYERS`, in any order.

        Returns:
            One ``[B, C, h, w]`` tensor per tap, in the order of ``taps``.
        """
        wanted = {LAYERS[name]: name for name in taps}
        found: dict[str, torch.Tensor] = {}
        x = (images - self.mean) / self.std
        for index, module in enumerate(self.features):
            x = module(x)
            if index in wanted:
                found[wanted[index]] = x
            if len(found) == len(wanted):
                break
        return [found[name] for name in taps]


def load_vgg19(cfg: ScoringConfig) -> VGG19Features:
    """The VGG19 stack with the checkpoint that ``cfg`` points at (CPU, eval mode).

    Raises:
        WeightsNotFoundError: No checkpoint file.
        WeightsFormatError: The file is not a VGG19 checkpoint in torchvision's format.
    """
    path = find_weights(cfg)
    log.info("loading VGG19 weights from %s", path)
    return VGG19Features(features_state_dict(_read_checkpoint(path), str(path)))


class PlacedNetwork:
    """One network kept on the CPU plus a copy per device and dtype it has been asked for."""

    def __init__(self, network: VGG19Features) -> None:
        """Wrap ``network`` (CPU, float32)."""
        self._copies: dict[tuple[torch.device, torch.dtype], VGG19Features] = {
            (torch.device("cpu"), torch.float32): network}
        self._base = network

    def like(self, tensor: torch.Tensor) -> VGG19Features:
        """The network on ``tensor``'s device and dtype."""
        key = (tensor.device, tensor.dtype)
        if key not in self._copies:
            self._copies[key] = copy.deepcopy(self._base).to(device=tensor.device,
                                                             dtype=tensor.dtype)
        return self._copies[key]

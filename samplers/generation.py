# SPDX-License-Identifier: GPL-3.0-or-later
"""Sampling parameters shared by every model backend, and per-candidate seeds.

Presets: ``paper`` (the paper's defaults: temperature 1.0, top-k 10, top-p 0.9) and
``released`` (the released evaluation script: 0.6 / 50 / 0.9); both allow 2,048 new tokens.
Candidate ``i`` of a job with seed ``s`` is generated with :func:`candidate_seed` (s, i), so it
does not depend on batching, on the replica or on the other candidates.
"""

from __future__ import annotations

import msgspec
import numpy as np

from matfarm.errors import InputError


class GenParams(msgspec.Struct, frozen=True, kw_only=True):
    """How tokens are drawn."""

    temperature: float = 1.0
    """0 means greedy."""
    top_k: int = 10
    """0 means no top-k cut."""
    top_p: float = 0.9
    max_tokens: int = 2048
    """New tokens at most (the paper's ``max_length``)."""
    ignore_eos: bool = False
    """Benchmarks only: always generate ``max_tokens``."""

    def check(self) -> GenParams:
        """Raise InputError for values out of bounds; returns self."""
        rules = [(0.0 <= self.temperature <= 10.0, "temperature must be in [0, 10]"),
                 (0 <= self.top_k <= 1_000_000, "top_k must be 0 (off) or positive"),
                 (0.0 < self.top_p <= 1.0, "top_p must be in (0, 1]"),
                 (1 <= self.max_tokens <= 32768, "max_tokens must be 1..32768")]
        for ok, message in rules:
            if not ok:
                raise InputError(message)
        return self


class ModelSettings(msgspec.Struct, frozen=True, kw_only=True):
    """What every local-model backend (hf, vllm) loads and how it samples."""

    model: str
    """Local model folder (config, weights, processor)."""
    adapter: str | None = None
    """hf: a VLMaterial checkpoint merged on load; vllm: a LoRA folder in peft format."""
    prompt: str = "finetuned"
    params: GenParams = GenParams()


PRESETS = {"paper": GenParams(), "released": GenParams(temperature=0.6, top_k=50, top_p=0.9)}


def gen_params(preset: str, temperature: float | None = None, top_k: int | None = None,
               top_p: float | None = None, max_tokens: int | None = None) -> GenParams:
    """A preset with the given values replaced (``None`` keeps the preset's)."""
    if preset not in PRESETS:
        raise InputError(f"unknown sampling preset {preset!r} (known: {', '.join(PRESETS)})")
    changes = {k: v for k, v in (("temperature", temperature), ("top_k", top_k),
                                 ("top_p", top_p), ("max_tokens", max_tokens)) if v is not None}
    return msgspec.structs.replace(PRESETS[preset], **changes).check()


def candidate_seed(seed: int, index: int) -> int:
    """A 31-bit seed for candidate ``index`` of a job seeded ``seed``."""
    state = np.random.SeedSequence([seed & 0xFFFFFFFF, index]).generate_state(1)
    return int(state[0]) & 0x7FFFFFFF

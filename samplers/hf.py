# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``hf`` sampler: a LLaVA-NeXT in transformers (the paper's own code path), CPU or GPU.

The model is a local folder (a merged checkpoint, or a base model plus a VLMaterial
checkpoint given as ``adapter``, merged on load). The prompt is built exactly as in training
and as the ``vllm`` backend builds it (``prompts.model_prompt``): the processor's chat template
over one user turn with the generation prompt, one BOS, no special tokens added by the
tokenizer. A batch repeats the one input along the batch dimension, as the paper does.

Sampling is seeded per candidate: a logits processor applies temperature, top-k and top-p and
draws each row's token with that row's own generator (seeded ``candidate_seed(seed, i)``),
then ``generate`` runs greedily over the one surviving token. Candidate i is therefore the
same whatever the batch it was generated in (up to the floating-point effects of batch size
on the logits).
"""

from __future__ import annotations

import asyncio
import io
import threading
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Any

from matfarm.errors import InputError
from matfarm.samplers.base import Candidate, SampleRequest
from matfarm.samplers.extract import screen
from matfarm.samplers.generation import GenParams, ModelSettings, candidate_seed
from matfarm.samplers.prompts import check_bos, check_prompt, model_prompt

MODEL_INPUTS = ("input_ids", "attention_mask", "pixel_values", "image_sizes")
"""What LLaVA-NeXT's ``generate`` takes from the processor's output."""


class HFSettings(ModelSettings, frozen=True, kw_only=True):
    """The ``hf`` sampler's model, prompt and sampling, and how it runs."""

    batch: int = 8
    """Candidates per ``generate`` call."""
    device: str = "auto"
    """``auto``: the first CUDA device if there is one, else the CPU."""
    dtype: str = "auto"
    threads: int = 0
    """CPU threads for torch (0: torch's default)."""


def seeded_processor(params: GenParams, seeds: list[int], device: Any) -> Any:
    """A logits processor that samples row r with a generator seeded ``seeds[r]``."""
    import torch
    from transformers import LogitsProcessor

    gens = [torch.Generator(device=device).manual_seed(s) for s in seeds]

    class SeededSampling(LogitsProcessor):
        def __call__(self, input_ids: Any, scores: Any) -> Any:
            scores = scores.float()
            if params.temperature == 0:
                pick = scores.argmax(dim=-1)
            else:
                logits = scores / params.temperature
                if params.top_k:
                    kth = torch.topk(logits, min(params.top_k, logits.shape[-1])).values[..., -1:]
                    logits = logits.masked_fill(logits < kth, float("-inf"))
                if params.top_p < 1.0:
                    ordered, order = torch.sort(logits, descending=True)
                    cum = ordered.softmax(-1).cumsum(-1)
                    drop = cum - ordered.softmax(-1) >= params.top_p  # keeps the first token
                    logits = logits.masked_fill(torch.zeros_like(drop).scatter(-1, order, drop),
                                              float("-inf"))
                probs = logits.softmax(-1)
                pick = torch.stack([torch.multinomial(probs[r], 1, generator=gens[r])[0]
                                    for r in range(probs.shape[0])])
            out = torch.full_like(scores, float("-inf"))
            out.scatter_(-1, pick[:, None], 0.0)
            return out

    return SeededSampling()


class HFSampler:
    """See the module docstring."""

    name = "hf"

    def __init__(self, settings: HFSettings) -> None:
        import torch

        from matfarm.samplers.checkpoint import apply_checkpoint, load_base

        check_prompt(settings.prompt)
        settings.params.check()
        if settings.batch < 1:
            raise InputError("batch must be at least 1")
        if settings.threads:
            torch.set_num_threads(settings.threads)
        device = settings.device
        if device == "auto":
            device = "cuda" if torch.cuda.is_available() else "cpu"
        self.settings = settings
        self.device = device
        self.model, self.processor = load_base(Path(settings.model), settings.dtype, device)
        if settings.adapter:
            self.report = apply_checkpoint(self.model, Path(settings.adapter))
        self.tokenizer = self.processor.tokenizer
        self.label = Path(settings.model).name + (f"+{Path(settings.adapter).name}"
                                                  if settings.adapter else "")
        self._lock = threading.Lock()
        self.prompt = model_prompt(self.processor, settings.prompt)
        self.prompt_text = self.prompt.text

    def _inputs(self, image_jpeg: bytes, rows: int) -> dict[str, Any]:
        from PIL import Image

        try:
            image = Image.open(io.BytesIO(image_jpeg)).convert("RGB")
        except Exception as err:
            raise InputError(f"the sampler could not read the input image: {err}") from err
        inputs = self.processor(images=image, text=self.prompt.text, return_tensors="pt",
                                add_special_tokens=False)
        check_bos(inputs["input_ids"][0].tolist(), self.tokenizer.bos_token_id)
        out = {}
        for key, value in inputs.items():
            if key not in MODEL_INPUTS:  # token_type_ids (transformers 4.x), which generate
                continue                 # refuses for LLaVA-NeXT
            value = value.to(self.device)
            if key == "pixel_values" and value.is_floating_point():
                value = value.to(self.model.dtype)
            out[key] = value.expand(rows, *value.shape[1:]) if rows > 1 else value
        return out

    def generate(self, image_jpeg: bytes, seeds: list[int]) -> list[tuple[str, str]]:
        """One response per seed: (text, finish reason ``stop`` or ``length``)."""
        import torch
        from transformers import GenerationConfig

        p = self.settings.params
        inputs = self._inputs(image_jpeg, len(seeds))
        eos = self.model.generation_config.eos_token_id
        if eos is None:
            eos = self.tokenizer.eos_token_id
        eos_ids = set(eos if isinstance(eos, list) else [eos])
        pad = self.tokenizer.pad_token_id if self.tokenizer.pad_token_id is not None \
            else next(iter(eos_ids))
        config = GenerationConfig(do_sample=False, max_new_tokens=p.max_tokens,
                                  min_new_tokens=p.max_tokens if p.ignore_eos else 0,
                                  eos_token_id=sorted(eos_ids), pad_token_id=pad,
                                  use_cache=True)
        with self._lock, torch.inference_mode():
            out = self.model.generate(**inputs, generation_config=config,
                                      logits_processor=[seeded_processor(p, seeds,
                                                                         self.device)])
        start = inputs["input_ids"].shape[1]
        results = []
        for row in out[:, start:].tolist():
            stopped = any(t in eos_ids for t in row)
            results.append((self.tokenizer.decode(row, skip_special_tokens=True),
                            "stop" if stopped else "length"))
        return results

    async def stream(self, request: SampleRequest) -> AsyncIterator[Candidate]:
        """Candidates ``start..n-1``, generated ``batch`` at a time in a thread."""
        for first in range(request.start, request.n, self.settings.batch):
            indices = list(range(first, min(first + self.settings.batch, request.n)))
            seeds = [candidate_seed(request.seed, i) for i in indices]
            responses = await asyncio.to_thread(self.generate, request.image_jpeg, seeds)
            for i, (text, finish) in zip(indices, responses, strict=True):
                yield screen(i, text, f"hf:{self.label}#{request.seed}.{i}", finish)

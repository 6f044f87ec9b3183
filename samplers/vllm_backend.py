# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``vllm`` sampler: a LLaVA-NeXT served by vLLM's continuous-batching engine on GPUs.

One replica holds one engine (``AsyncLLMEngine``, the engine behind ``vllm.LLM`` and
``vllm serve``), so the candidates of every job streaming from the replica are batched
together as they arrive. The prompt goes in as token ids (:func:`engine_prompt`), the ones
``prompts.model_prompt`` builds for the ``hf`` sampler too: vLLM tokenises a text prompt with
the tokenizer's special tokens, which for LLaMA 3 would put a second BOS after the one the
chat template writes. The ids hold one image placeholder, which vLLM's LLaVA-NeXT processor
expands for the image given as multi-modal data, as transformers' processor does. Each
candidate is its own request with ``n=1`` and ``seed=candidate_seed(seed, i)``, so it does not
depend on what else the engine is running.
A stream submits up to ``window`` requests ahead of the candidate it is waiting for and aborts
the ones still running when it is closed.

A model is a local folder: a merged checkpoint (``matfarm model merge``), or, where the
installed vLLM supports LoRA on LLaVA-NeXT, a base with the projector merged plus
``adapter`` (``matfarm model merge --lora-out``), loaded with ``enable_lora``. Tensor
parallelism inside a Ray actor uses the ``mp`` executor (ECOSYSTEM.md 1.4).
"""

from __future__ import annotations

import asyncio
import io
import uuid
from collections.abc import AsyncIterator
from pathlib import Path
from typing import Any

from matfarm.errors import ConfigError, InputError, SamplerError
from matfarm.samplers.base import Candidate, SampleRequest
from matfarm.samplers.extract import screen
from matfarm.samplers.generation import GenParams, ModelSettings, candidate_seed
from matfarm.samplers.prompts import ModelPrompt, check_prompt, model_prompt


class VLLMSettings(ModelSettings, frozen=True, kw_only=True):
    """A vLLM replica's model, prompt and sampling, and its engine settings."""

    tensor_parallel: int = 1
    max_model_len: int = 8192
    """Prompt (about 2,900 tokens with the image) plus 2,048 new tokens must fit."""
    gpu_memory_utilization: float = 0.85
    window: int = 64
    """Requests a stream keeps in the engine ahead of the candidate it waits for."""
    dtype: str = "auto"
    max_lora_rank: int = 16


def lora_supported() -> bool:
    """Whether the installed vLLM accepts LoRA adapters for LLaVA-NeXT."""
    try:
        from vllm.model_executor.models.interfaces import supports_lora
        from vllm.model_executor.models.llava_next import LlavaNextForConditionalGeneration
    except ImportError:
        return False
    return bool(supports_lora(LlavaNextForConditionalGeneration))


def engine_args(settings: VLLMSettings) -> dict[str, Any]:
    """Keyword arguments for vLLM's ``AsyncEngineArgs``/``LLM`` for these settings."""
    args: dict[str, Any] = {
        "model": settings.model, "tokenizer": settings.model, "dtype": settings.dtype,
        "tensor_parallel_size": settings.tensor_parallel,
        "max_model_len": settings.max_model_len,
        "gpu_memory_utilization": settings.gpu_memory_utilization,
        "limit_mm_per_prompt": {"image": 1}, "seed": 0}
    if settings.tensor_parallel > 1:
        args["distributed_executor_backend"] = "mp"
    if settings.adapter:
        args.update(enable_lora=True, max_lora_rank=settings.max_lora_rank, max_loras=1)
    return args


def engine_prompt(prompt: ModelPrompt, image: Any) -> dict[str, Any]:
    """The request vLLM's ``generate`` takes (a ``TokensPrompt``): the prompt's token ids, one
    BOS first, and the image as multi-modal data."""
    return {"prompt_token_ids": list(prompt.token_ids), "multi_modal_data": {"image": image}}


def sampling_params(params: GenParams, seed: int) -> Any:
    """vLLM ``SamplingParams`` for one candidate."""
    from vllm import SamplingParams

    return SamplingParams(n=1, temperature=params.temperature, top_k=params.top_k or -1,
                          top_p=params.top_p, max_tokens=params.max_tokens, seed=seed,
                          ignore_eos=params.ignore_eos)


class VLLMSampler:
    """See the module docstring."""

    name = "vllm"

    def __init__(self, settings: VLLMSettings) -> None:
        try:
            import vllm
        except ImportError as err:
            raise ConfigError("the vllm sampler needs the vllm package (a CUDA machine:"
                              " pip install 'matfarm[vllm]')") from err
        from transformers import AutoProcessor

        check_prompt(settings.prompt)
        settings.params.check()
        if not (Path(settings.model) / "config.json").is_file():
            raise InputError(f"{settings.model}: not a model folder (no config.json)")
        if settings.adapter and not lora_supported():
            raise ConfigError(f"vllm {vllm.__version__} has no LoRA for LLaVA-NeXT: merge the"
                              " checkpoint (matfarm model merge) and serve the merged model")
        self.settings = settings
        processor = AutoProcessor.from_pretrained(settings.model)
        self.prompt = model_prompt(processor, settings.prompt)
        self.engine = vllm.AsyncLLMEngine.from_engine_args(
            vllm.AsyncEngineArgs(**engine_args(settings)))
        self.lora = None
        if settings.adapter:
            from vllm.lora.request import LoRARequest

            self.lora = LoRARequest("vlmaterial", 1, settings.adapter)
        self.label = Path(settings.model).name

    async def _one(self, image: Any, seed: int, request_id: str) -> tuple[str, str | None]:
        final = None
        async for out in self.engine.generate(
                engine_prompt(self.prompt, image),
                sampling_params(self.settings.params, seed), request_id,
                lora_request=self.lora):
            final = out
        if final is None or not final.outputs:
            raise SamplerError(f"vllm returned no output for request {request_id}")
        return final.outputs[0].text, final.outputs[0].finish_reason

    async def stream(self, request: SampleRequest) -> AsyncIterator[Candidate]:
        """Candidates ``start..n-1`` in order, up to ``window`` in the engine at once."""
        from PIL import Image

        try:
            image = Image.open(io.BytesIO(request.image_jpeg)).convert("RGB")
        except Exception as err:
            raise InputError(f"the sampler could not read the input image: {err}") from err
        job = uuid.uuid4().hex[:12]
        tasks: dict[int, asyncio.Task] = {}
        ids: dict[int, str] = {}
        nxt = request.start

        def top_up(i: int) -> None:
            nonlocal nxt
            while nxt < request.n and nxt < i + self.settings.window:
                ids[nxt] = f"{job}-{nxt}"
                tasks[nxt] = asyncio.create_task(self._one(
                    image, candidate_seed(request.seed, nxt), ids[nxt]))
                nxt += 1

        try:
            for i in range(request.start, request.n):
                top_up(i)
                text, finish = await tasks.pop(i)
                yield screen(i, text, f"vllm:{self.label}#{request.seed}.{i}", finish)
        finally:
            for i, task in tasks.items():
                task.cancel()
                await self.engine.abort(ids[i])

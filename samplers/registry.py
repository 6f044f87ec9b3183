# SPDX-License-Identifier: GPL-3.0-or-later
"""Sampler names, and the factories that build a model sampler from a job's choices.

``library`` is built by the pipeline (it needs the job's library index); ``hf``, ``vllm`` and
``openai`` are built here from a :class:`ModelChoice` and the process settings. A factory is
a picklable callable, so a Ray replica can call it where it runs.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

import msgspec

from matfarm.errors import ConfigError, InputError
from matfarm.samplers.generation import GenParams
from matfarm.samplers.prompts import check_prompt

MODEL_SAMPLERS = ("hf", "vllm", "openai")
SAMPLERS = ("library", *MODEL_SAMPLERS)


class ModelChoice(msgspec.Struct, frozen=True, kw_only=True):
    """What a job asks of a model sampler."""

    sampler: str
    model: str | None = None
    """hf/vllm: local model folder; openai: the endpoint's model name (settings' default)."""
    adapter: str | None = None
    prompt: str = "auto"
    """``auto``: ``gpt`` for openai, ``finetuned`` otherwise."""
    params: GenParams = GenParams()

    def check(self) -> ModelChoice:
        """Raise InputError for an unusable choice; returns self."""
        if self.sampler not in MODEL_SAMPLERS:
            raise InputError(f"sampler must be one of {', '.join(SAMPLERS)}")
        if self.sampler in ("hf", "vllm") and not self.model:
            raise InputError(f"the {self.sampler} sampler needs a model folder (--model)")
        if self.adapter and self.sampler == "openai":
            raise InputError("an adapter is given to the server, not to the openai sampler")
        if self.prompt != "auto":
            check_prompt(self.prompt)
        self.params.check()
        return self

    @property
    def prompt_name(self) -> str:
        """The prompt that will be sent."""
        if self.prompt != "auto":
            return self.prompt
        return "gpt" if self.sampler == "openai" else "finetuned"


def model_factory(choice: ModelChoice, env: Any, gpus: bool,
                  resources: dict[str, float] | None = None,
                  ) -> tuple[Callable[[], Any], dict[str, Any]]:
    """(factory, Ray actor options) for a replica of ``choice`` (``env``: Settings;
    ``resources``: the cluster's, which decide where GPU replicas may go)."""
    from matfarm.cluster.resources import gpu_sampler_options

    choice.check()
    if choice.sampler == "hf":
        from matfarm.samplers.hf import HFSampler, HFSettings

        device = env.hf_device if env.hf_device != "auto" else ("cuda" if gpus else "cpu")
        settings = HFSettings(model=choice.model, adapter=choice.adapter,
                              prompt=choice.prompt_name, params=choice.params,
                              batch=env.hf_batch, device=device)
        # On CPU the replica shares the cores with the renders (the two mostly alternate).
        options = gpu_sampler_options(1, resources or {}) if device == "cuda" \
            else {"num_cpus": 0}
        return functools.partial(HFSampler, settings), options
    if choice.sampler == "vllm":
        from matfarm.samplers.vllm_backend import VLLMSampler, VLLMSettings

        if not gpus:
            raise ConfigError("the vllm sampler needs a GPU in the cluster")
        settings = VLLMSettings(model=choice.model, adapter=choice.adapter,
                                prompt=choice.prompt_name, params=choice.params,
                                tensor_parallel=env.vllm_tensor_parallel)
        return functools.partial(VLLMSampler, settings), gpu_sampler_options(
            env.vllm_tensor_parallel, resources or {})
    from matfarm.samplers.openai_api import OpenAISampler, OpenAISettings

    if not env.openai_base_url:
        raise ConfigError("the openai sampler needs MATFARM_OPENAI_BASE_URL")
    model = choice.model or env.openai_model
    if not model:
        raise ConfigError("the openai sampler needs a model name (--model or"
                          " MATFARM_OPENAI_MODEL)")
    settings = OpenAISettings(base_url=env.openai_base_url, model=model,
                              api_key=env.openai_api_key, prompt=choice.prompt_name,
                              params=choice.params, concurrency=env.openai_concurrency,
                              dialect=env.openai_dialect)
    return functools.partial(OpenAISampler, settings), {"num_cpus": 0}

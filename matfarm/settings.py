# SPDX-License-Identifier: GPL-3.0-or-later
"""The one place matfarm reads its environment. Everything else receives settings objects.

| variable | meaning | default |
|---|---|---|
| ``MATFARM_NODE_GROUPS`` | folder of the node-group library (``index.json`` + ``.blend``) | none |
| ``MATFARM_WORKER_PYTHON`` | interpreter that runs Blender children (needs bpy) | this one |
| ``MATFARM_MAX_RENDERS`` | recycle a Blender child after this many requests | 500 |
| ``MATFARM_RECYCLE_RSS_MB`` | recycle a child whose memory passes this (MiB) | 1536 |
| ``MATFARM_MAX_NODES`` | node-count cap per program | 256 |
| ``MATFARM_RENDER_TIMEOUT_S`` | the service's limit on one render (seconds) | 120 |
| ``MATFARM_RENDER_MEMORY_MB`` | the service's limit on one render's memory (MiB) | 4096 |
| ``MATFARM_VGG19_WEIGHTS`` | VGG19 checkpoint (torchvision ``IMAGENET1K_V1`` format) | hub cache |
| ``TORCH_HOME`` | torch hub root (``XDG_CACHE_HOME/torch`` if unset) | ``~/.cache/torch`` |
| ``MATFARM_CLIP_MODEL`` | Hugging Face id of the CLIP model | ``openai/clip-vit-base-patch32`` |
| ``MATFARM_CLIP_DIR`` | local folder of a saved CLIP model | HF cache |
| ``MATFARM_TOKENIZER`` | local folder of the LLaMA 3 tokenizer (token budget) | estimate |
| ``MATFARM_CACHE_DIR`` | cache of library renders and graphs | ``~/.cache/matfarm`` |
| ``MATFARM_RAY_ADDRESS`` | existing Ray cluster to use (``host:port``) | embedded local Ray |
| ``MATFARM_HF_DEVICE`` | ``hf`` sampler device: ``auto``, ``cpu``, ``cuda`` | ``auto`` |
| ``MATFARM_HF_BATCH`` | ``hf`` sampler: candidates per ``generate`` call | 8 |
| ``MATFARM_VLLM_TP`` | ``vllm`` sampler: tensor-parallel GPUs per replica | 1 |
| ``MATFARM_SAMPLER_REPLICAS`` | sampler replicas per backend | 1 |
| ``MATFARM_OPENAI_BASE_URL`` | ``openai`` sampler endpoint (``http://host:port/v1``) | none |
| ``MATFARM_OPENAI_MODEL`` | ``openai`` sampler default model name | none |
| ``MATFARM_OPENAI_API_KEY`` | ``openai`` sampler key (``OPENAI_API_KEY`` if unset) | none |
| ``MATFARM_OPENAI_CONCURRENCY`` | ``openai`` sampler requests in flight per stream | 8 |
| ``MATFARM_OPENAI_DIALECT`` | ``openai`` sampler fields: ``openai``, ``vllm``, ``auto`` | auto |
| ``MATFARM_REDIS_URL`` | job service Redis (``redis://``, ``unix://``); unset: its own | local |
| ``MATFARM_DATA_DIR`` | service data: artifacts, local Redis files | ``~/.local/share/matfarm`` |
| ``MATFARM_MODELS_DIR`` | models the service may serve (jobs name a subfolder) | none |
| ``MATFARM_RECLAIM_MS`` | a job idle this long in a dead runner's hands is taken over | 30000 |
| ``MATFARM_AUTH_FAILURES`` | unknown tokens per client address and window, then 429 (0: off) | 20 |
| ``MATFARM_AUTH_WINDOW_S`` | that window in seconds (an address's first failure opens it) | 60 |
| ``MATFARM_TOKEN`` | API token for ``matfarm submit`` / ``status`` | none |
| ``MATFARM_JOB_RENDER_BUDGET_S`` | worker seconds one service job may render (0: none) | 14400 |
| ``MATFARM_BATCH_RENDER_BUDGET_S`` | worker seconds a service batch may render (0: none) | 172800 |
| ``MATFARM_USER_JOBS`` | unfinished jobs one token owner may have (0: no limit) | 100 |
| ``MATFARM_ISOLATION`` | Blender child sandbox: ``strict``, ``basic``, ``off`` | strict if it can |
| ``HF_HUB_CACHE`` | Hugging Face hub cache (``HF_HOME/hub`` if unset) | transformers' default |
"""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from matfarm.errors import ConfigError


@dataclass(frozen=True)
class Settings:
    """Process-wide settings, read once by an entry point and passed down."""

    node_groups: str | None = None
    """Node-group library folder."""
    worker_python: str = sys.executable
    """Interpreter for Blender children."""
    max_renders: int = 500
    """Requests per Blender child before it is recycled."""
    recycle_rss_mb: float = 1536.0
    """Resident memory (MiB) above which a child is recycled after its request."""
    max_nodes: int = 256
    """Node-count cap per program."""
    render_timeout_s: float = 120.0
    """The job service's limit on one render's wall time."""
    render_memory_mb: int = 4096
    """The job service's limit on one render's resident memory."""
    vgg19_weights: str | None = None
    """VGG19 checkpoint file; ``None``: the torch hub cache under ``torch_home``."""
    torch_home: str | None = None
    """torch hub root; ``None``: ``~/.cache/torch``."""
    clip_model: str = "openai/clip-vit-base-patch32"
    """Hugging Face id of the CLIP model used by the ``clip`` metric."""
    clip_dir: str | None = None
    """Local folder of a saved CLIP model; ``None``: look ``clip_model`` up in ``hf_cache``."""
    hf_cache: str | None = None
    """Hugging Face hub cache folder; ``None``: transformers' default."""
    tokenizer: str | None = None
    """Local folder of the LLaMA 3 tokenizer for token budgets; ``None``: the estimate."""
    cache_dir: str = "~/.cache/matfarm"
    """Cache of library renders and graphs (content-addressed)."""
    ray_address: str | None = None
    """Existing Ray cluster; ``None``: an embedded local Ray."""
    hf_device: str = "auto"
    """Device of the ``hf`` sampler."""
    hf_batch: int = 8
    """Candidates per ``generate`` call of the ``hf`` sampler."""
    vllm_tensor_parallel: int = 1
    """GPUs per ``vllm`` replica."""
    sampler_replicas: int = 1
    """Replicas per sampler backend."""
    openai_base_url: str | None = None
    openai_model: str | None = None
    openai_api_key: str | None = field(default=None, repr=False)
    openai_concurrency: int = 8
    openai_dialect: str = "auto"
    """What the endpoint accepts: ``openai`` (standard fields only), ``vllm`` (vLLM/SGLang
    extensions such as ``top_k``), ``auto`` (the endpoint's ``/models`` decides)."""
    redis_url: str | None = None
    """Redis of the job service; ``None``: the data folder's own (``api.localredis``)."""
    data_dir: str = "~/.local/share/matfarm"
    models_dir: str | None = None
    api_token: str | None = field(default=None, repr=False)
    reclaim_ms: int = 30000
    auth_failures: int = 20
    """Unknown API tokens one client address may present per window before every request
    from it gets 429 until the window ends (0: no limit)."""
    auth_window_s: int = 60
    """The rate-limit window (seconds), opened by an address's first unknown token."""
    job_render_budget_s: int = 14400
    """Worker seconds of rendering a service job may use before it stops with what it has
    (``jobs.budget``; 0: no limit); each pipeline run inside a batch gets the same."""
    batch_render_budget_s: int = 172800
    """Worker seconds a service batch may use in all; past it, its items not yet started are
    skipped (``jobs.budget``; 0: no limit)."""
    user_jobs: int = 100
    """Unfinished (queued or running) jobs one token owner may have; a submission past it
    gets 429 (0: no limit)."""
    isolation: str = "auto"
    """OS sandbox of Blender children (``workers/isolation.py``): ``strict``, ``basic``,
    ``off``, or ``auto`` (unset: strict where the kernel allows it, else basic)."""


def _int(env: Mapping[str, str], key: str, default: int) -> int:
    raw = env.get(key)
    if raw is None or raw == "":
        return default
    try:
        return int(raw)
    except ValueError as err:
        raise ConfigError(f"{key} must be an integer, got {raw!r}") from err


def _at_least(env: Mapping[str, str], key: str, default: int, low: int) -> int:
    value = _int(env, key, default)
    if value < low:
        raise ConfigError(f"{key} must be at least {low}, got {value}")
    return value


def _choice(env: Mapping[str, str], key: str, allowed: tuple[str, ...]) -> str:
    raw = env.get(key) or allowed[0]
    if raw not in allowed:
        raise ConfigError(f"{key} must be one of {', '.join(allowed)}, got {raw!r}")
    return raw


def load_settings(env: Mapping[str, str] | None = None) -> Settings:
    """Settings from the environment (``os.environ`` unless given)."""
    env = os.environ if env is None else env
    return Settings(
        node_groups=env.get("MATFARM_NODE_GROUPS") or None,
        worker_python=env.get("MATFARM_WORKER_PYTHON") or sys.executable,
        max_renders=_int(env, "MATFARM_MAX_RENDERS", 500),
        recycle_rss_mb=float(_int(env, "MATFARM_RECYCLE_RSS_MB", 1536)),
        max_nodes=_int(env, "MATFARM_MAX_NODES", 256),
        render_timeout_s=float(_at_least(env, "MATFARM_RENDER_TIMEOUT_S", 120, 1)),
        render_memory_mb=_at_least(env, "MATFARM_RENDER_MEMORY_MB", 4096, 256),
        vgg19_weights=env.get("MATFARM_VGG19_WEIGHTS") or None,
        torch_home=_torch_home(env),
        clip_model=env.get("MATFARM_CLIP_MODEL") or "openai/clip-vit-base-patch32",
        clip_dir=env.get("MATFARM_CLIP_DIR") or None,
        tokenizer=env.get("MATFARM_TOKENIZER") or None,
        cache_dir=env.get("MATFARM_CACHE_DIR") or "~/.cache/matfarm",
        ray_address=env.get("MATFARM_RAY_ADDRESS") or None,
        hf_device=_choice(env, "MATFARM_HF_DEVICE", ("auto", "cpu", "cuda")),
        hf_batch=_int(env, "MATFARM_HF_BATCH", 8),
        vllm_tensor_parallel=_int(env, "MATFARM_VLLM_TP", 1),
        sampler_replicas=_int(env, "MATFARM_SAMPLER_REPLICAS", 1),
        openai_base_url=env.get("MATFARM_OPENAI_BASE_URL") or None,
        openai_model=env.get("MATFARM_OPENAI_MODEL") or None,
        openai_api_key=env.get("MATFARM_OPENAI_API_KEY") or env.get("OPENAI_API_KEY") or None,
        openai_concurrency=_int(env, "MATFARM_OPENAI_CONCURRENCY", 8),
        openai_dialect=_choice(env, "MATFARM_OPENAI_DIALECT", ("auto", "openai", "vllm")),
        redis_url=env.get("MATFARM_REDIS_URL") or None,
        data_dir=env.get("MATFARM_DATA_DIR") or "~/.local/share/matfarm",
        models_dir=env.get("MATFARM_MODELS_DIR") or None,
        api_token=env.get("MATFARM_TOKEN") or None,
        reclaim_ms=_int(env, "MATFARM_RECLAIM_MS", 30000),
        auth_failures=_at_least(env, "MATFARM_AUTH_FAILURES", 20, 0),
        auth_window_s=_at_least(env, "MATFARM_AUTH_WINDOW_S", 60, 1),
        hf_cache=_hf_cache(env),
        job_render_budget_s=_at_least(env, "MATFARM_JOB_RENDER_BUDGET_S", 14400, 0),
        batch_render_budget_s=_at_least(env, "MATFARM_BATCH_RENDER_BUDGET_S", 172800, 0),
        user_jobs=_at_least(env, "MATFARM_USER_JOBS", 100, 0),
        isolation=_choice(env, "MATFARM_ISOLATION", ("auto", "strict", "basic", "off")),
    )


CHILD_ENV_ALLOWED = ("PATH", "LANG", "LANGUAGE", "TZ", "OCIO", "PYTHONPATH", "PYTHONHASHSEED",
                     "OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                     "CUDA_VISIBLE_DEVICES", "NVIDIA_VISIBLE_DEVICES",
                     "NVIDIA_DRIVER_CAPABILITIES", "HIP_VISIBLE_DEVICES", "ROCR_VISIBLE_DEVICES",
                     "LD_LIBRARY_PATH")
"""Variables an isolated Blender child inherits (besides ``LC_*``); all others are dropped."""
_SECRET_WORDS = ("KEY", "TOKEN", "SECRET", "PASSWORD", "PASSWD", "CREDENTIAL", "AUTH",
                 "REDIS", "COOKIE", "SESSION")


def child_environment(workdir: Path, env: Mapping[str, str] | None = None) -> dict[str, str]:
    """The environment of an isolated Blender child: the allow-listed part of ``env``
    (``os.environ`` unless given), never a variable whose name looks like a secret, with
    ``HOME`` and the temp dirs inside its private ``workdir``."""
    env = os.environ if env is None else env
    out = {}
    for key, value in env.items():
        if key not in CHILD_ENV_ALLOWED and not key.startswith("LC_"):
            continue
        if any(word in key.upper() for word in _SECRET_WORDS):
            continue
        out[key] = value
    out.setdefault("PATH", "/usr/local/bin:/usr/bin:/bin")
    home, tmp = workdir / "home", workdir / "tmp"
    out.update(HOME=str(home), TMPDIR=str(tmp), TMP=str(tmp), TEMP=str(tmp),
               XDG_CACHE_HOME=str(home / ".cache"), XDG_CONFIG_HOME=str(home / ".config"),
               PYTHONNOUSERSITE="1", PYTHONDONTWRITEBYTECODE="1")
    return out


def _torch_home(env: Mapping[str, str]) -> str | None:
    if env.get("TORCH_HOME"):
        return env["TORCH_HOME"]
    if env.get("XDG_CACHE_HOME"):
        return os.path.join(env["XDG_CACHE_HOME"], "torch")
    return None


def _hf_cache(env: Mapping[str, str]) -> str | None:
    if env.get("HF_HUB_CACHE"):
        return env["HF_HUB_CACHE"]
    if env.get("HF_HOME"):
        return os.path.join(env["HF_HOME"], "hub")
    return None

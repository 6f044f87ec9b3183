# SPDX-License-Identifier: GPL-3.0-or-later
"""VLMaterial checkpoints: the trained projector and the LoRA adapter, merged into a LLaVA-NeXT.

A VLMaterial fine-tune is stored as two files beside an ``adapter_config.json`` (REFERENCE.md
7.1): ``base_model.bin``, the non-LoRA trainable weights (the multi-modal projector) with keys
prefixed ``base_model.model.``, and ``adapter_model.bin`` (or ``.safetensors``), a peft LoRA
(r=8, alpha=32) on every linear layer of the language model. Its key names follow
transformers 4.45 (``language_model.model.layers...``); current transformers names the same
modules ``model.language_model.layers...``, so names are mapped onto the model at hand.

:func:`apply_checkpoint` loads the projector and merges the LoRA in place
(``W += scale * B @ A``, ``scale = alpha / r``, or ``alpha / sqrt(r)`` with rsLoRA: what
peft's ``merge_and_unload`` computes); :func:`merge` writes the result as a plain LLaVA-NeXT
checkpoint that every backend serves. :func:`split_for_vllm` writes the base with the projector
plus the adapter alone in peft's safetensors format, for vLLM's LoRA path. Pickled ``.bin``
files load with ``weights_only=True``: they can hold tensors only, never code.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from matfarm.errors import InputError

PROJECTOR_FILE = "base_model.bin"
ADAPTER_FILES = ("adapter_model.safetensors", "adapter_model.bin")
ADAPTER_CONFIG = "adapter_config.json"
PEFT_PREFIX = "base_model.model."
PROVENANCE = "matfarm-merge.json"

# transformers 4.45 module paths -> current ones (LlavaNextForConditionalGeneration).
_RENAMES = (("language_model.model.", "model.language_model."),
            ("language_model.lm_head.", "lm_head."),
            ("multi_modal_projector.", "model.multi_modal_projector."),
            ("vision_tower.", "model.vision_tower."),
            ("image_newline", "model.image_newline"))


@dataclass
class MergeReport:
    """What a merge did."""

    projector_tensors: int = 0
    lora_pairs: int = 0
    scale: float = 0.0
    skipped: list[str] = field(default_factory=list)
    """Adapter tensors that were not LoRA A/B weights (refused unless empty)."""


def _to_model_name(key: str, names: set[str]) -> str | None:
    """``key`` as a name in ``names`` (the model's parameters or modules), mapped if needed."""
    if key in names:
        return key
    for old, new in _RENAMES:
        if key.startswith(old) and new + key[len(old):] in names:
            return new + key[len(old):]
    return None


def _load_tensors(path: Path) -> dict[str, Any]:
    import torch

    if path.suffix == ".safetensors":
        from safetensors.torch import load_file

        return load_file(str(path))
    try:
        data = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # a pickle that is not plain tensors
        raise InputError(f"{path}: not a tensor file ({type(err).__name__}: {err})") from err
    if not isinstance(data, dict):
        raise InputError(f"{path}: expected a state dict, got {type(data).__name__}")
    return data


def adapter_file(checkpoint: Path) -> Path | None:
    """The checkpoint's adapter weights file, if it has one."""
    for name in ADAPTER_FILES:
        if (checkpoint / name).is_file():
            return checkpoint / name
    return None


def _strip(key: str) -> str:
    return key[len(PEFT_PREFIX):] if key.startswith(PEFT_PREFIX) else key


def load_projector(model: Any, checkpoint: Path) -> int:
    """Load ``base_model.bin`` into ``model``; the number of tensors loaded (0: no file)."""
    import torch

    path = checkpoint / PROJECTOR_FILE
    if not path.is_file():
        return 0
    params = dict(model.named_parameters())
    params.update(dict(model.named_buffers()))
    unknown, names, tensors = [], set(params), _load_tensors(path)
    with torch.no_grad():
        for key, tensor in tensors.items():
            name = _to_model_name(_strip(key), names)
            if name is None:
                unknown.append(key)
                continue
            if tuple(params[name].shape) != tuple(tensor.shape):
                raise InputError(f"{path}: {key} has shape {tuple(tensor.shape)}, the model's"
                                 f" {name} has {tuple(params[name].shape)}")
            params[name].copy_(tensor.to(params[name].dtype))
    if unknown:
        raise InputError(f"{path}: {len(unknown)} tensors match no parameter of the model,"
                         f" e.g. {unknown[0]} (is BASE the model this checkpoint was trained on?)")
    return len(tensors)


def lora_scale(config: dict[str, Any]) -> float:
    """peft's LoRA scaling for an ``adapter_config.json``."""
    if config.get("use_dora"):
        raise InputError("DoRA adapters are not supported (merge them with peft first)")
    r, alpha = int(config["r"]), float(config.get("lora_alpha", config["r"]))
    return alpha / r ** 0.5 if config.get("use_rslora") else alpha / r


_LORA = re.compile(r"^(?P<module>.+)\.lora_(?P<ab>[AB])(?:\.(?P<adapter>[^.]+))?\.weight$")


def read_lora(model: Any, checkpoint: Path) -> tuple[Path, dict[str, Any],
                                                     dict[str, dict[str, Any]]] | None:
    """The checkpoint's LoRA: (file, adapter config, {model module name: {"A", "B"}});
    None when it has no adapter file. Every tensor must be an A/B half of a linear layer of
    ``model``."""
    path = adapter_file(checkpoint)
    if path is None:
        return None
    cfg_path = checkpoint / ADAPTER_CONFIG
    if not cfg_path.is_file():
        raise InputError(f"{checkpoint}: {path.name} has no {ADAPTER_CONFIG} beside it")
    config = json.loads(cfg_path.read_text(encoding="utf-8"))
    names = {n for n, _ in model.named_modules()}
    pairs: dict[str, dict[str, Any]] = {}
    for key, tensor in _load_tensors(path).items():
        m = _LORA.match(_strip(key))
        if m is None:
            raise InputError(f"{path}: {key} is not a LoRA A/B weight (adapters with"
                             " modules_to_save or other extras are not supported)")
        name = _to_model_name(m["module"], names)
        if name is None:
            raise InputError(f"{path}: LoRA weights for {m['module']} match no linear layer"
                             " of the model")
        pairs.setdefault(name, {})[m["ab"]] = tensor
    for name, ab in pairs.items():
        if set(ab) != {"A", "B"}:
            raise InputError(f"{path}: LoRA weights for {name} lack their A or B half")
    return path, config, pairs


def merge_lora(model: Any, checkpoint: Path) -> tuple[int, float]:
    """Merge the checkpoint's LoRA into ``model`` in place; (pairs merged, scale)."""
    import torch

    found = read_lora(model, checkpoint)
    if found is None:
        return 0, 0.0
    path, config, pairs = found
    scale = lora_scale(config)
    modules = dict(model.named_modules())
    with torch.no_grad():
        for name, ab in pairs.items():
            weight = modules[name].weight
            delta = (ab["B"].float() @ ab["A"].float()) * scale
            if tuple(delta.shape) != tuple(weight.shape):
                raise InputError(f"{path}: LoRA for {name} is {tuple(delta.shape)}, the layer"
                                 f" is {tuple(weight.shape)}")
            weight += delta.to(weight.dtype)
    return len(pairs), scale


def apply_checkpoint(model: Any, checkpoint: Path) -> MergeReport:
    """Load the projector and merge the LoRA of a VLMaterial checkpoint into ``model``."""
    if not checkpoint.is_dir():
        raise InputError(f"{checkpoint}: not a checkpoint folder")
    report = MergeReport(projector_tensors=load_projector(model, checkpoint))
    report.lora_pairs, report.scale = merge_lora(model, checkpoint)
    if not report.projector_tensors and not report.lora_pairs:
        raise InputError(f"{checkpoint}: neither {PROJECTOR_FILE} nor an adapter file found")
    return report


def dtype_arg(dtype: Any) -> dict[str, Any]:
    """The keyword that sets a model's dtype in ``from_pretrained`` / ``_from_config``:
    ``dtype`` from transformers 4.56 on, ``torch_dtype`` before (older releases take
    ``dtype=`` without a word and load in float32: 32 GB for the 8B model)."""
    import transformers

    found = re.match(r"(\d+)\.(\d+)", transformers.__version__)
    old = found is not None and (int(found[1]), int(found[2])) < (4, 56)
    return {"torch_dtype" if old else "dtype": dtype}


def load_base(base: Path, dtype: str = "auto", device: str = "cpu") -> tuple[Any, Any]:
    """(model, processor) of a local LLaVA-NeXT folder."""
    from transformers import AutoProcessor, LlavaNextForConditionalGeneration

    if not (base / "config.json").is_file():
        raise InputError(f"{base}: not a model folder (no config.json)")
    model = LlavaNextForConditionalGeneration.from_pretrained(str(base), **dtype_arg(dtype),
                                                              device_map=device)
    return model.eval(), AutoProcessor.from_pretrained(str(base))


def _digest(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def merge(base: Path, checkpoint: Path, out: Path, dtype: str = "auto") -> MergeReport:
    """Write ``out``: ``base`` with the checkpoint's projector and LoRA merged, plus its
    processor and a provenance record."""
    model, processor = load_base(base, dtype)
    report = apply_checkpoint(model, checkpoint)
    _save(model, processor, out, base, checkpoint, report)
    return report


def split_for_vllm(base: Path, checkpoint: Path, out: Path, lora_out: Path,
                   dtype: str = "auto") -> MergeReport:
    """``out``: base + projector; ``lora_out``: the LoRA alone (peft format, current names)."""
    import torch
    from safetensors.torch import save_file

    model, processor = load_base(base, dtype)
    report = MergeReport(projector_tensors=load_projector(model, checkpoint))
    found = read_lora(model, checkpoint)
    if found is None:
        raise InputError(f"{checkpoint}: no adapter file to split out")
    _, config, pairs = found
    report.scale = lora_scale(config)
    # Full module names as targets: the vision tower has the language model's short names.
    tensors = {f"{PEFT_PREFIX}{name}.lora_{ab}.weight": t.to(torch.float32)
               for name, halves in pairs.items() for ab, t in halves.items()}
    targets = set(pairs)
    report.lora_pairs = len(tensors) // 2
    lora_out.mkdir(parents=True, exist_ok=True)
    save_file(tensors, str(lora_out / "adapter_model.safetensors"))
    clean = {k: config[k] for k in ("r", "lora_alpha", "lora_dropout", "use_rslora", "bias")
             if k in config}
    clean.update(peft_type="LORA", task_type="CAUSAL_LM", target_modules=sorted(targets),
                 base_model_name_or_path=str(out))
    (lora_out / ADAPTER_CONFIG).write_text(json.dumps(clean, indent=2) + "\n", encoding="utf-8")
    _save(model, processor, out, base, checkpoint, report)
    return report


def _save(model: Any, processor: Any, out: Path, base: Path, checkpoint: Path,
          report: MergeReport) -> None:
    out.mkdir(parents=True, exist_ok=True)
    model.save_pretrained(str(out))
    processor.save_pretrained(str(out))
    files = [p for p in [checkpoint / PROJECTOR_FILE, adapter_file(checkpoint)]
             if p is not None and p.is_file()]
    record = {"base": str(base), "checkpoint": str(checkpoint),
              "sha256": {p.name: _digest(p) for p in files},
              "projector_tensors": report.projector_tensors, "lora_pairs": report.lora_pairs,
              "lora_scale": report.scale}
    (out / PROVENANCE).write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")

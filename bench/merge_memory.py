# SPDX-License-Identifier: GPL-3.0-or-later
"""Peak CPU memory of ``matfarm model merge`` for the 8B LLaVA-NeXT, measured on cut-down copies.

The full llama3-llava-next-8b in bfloat16 is 16.7 GB of weights: with the other processes on a
24 GB machine it cannot be built and merged here. The script instead writes randomly
initialised LLaVA-NeXTs with the real configuration (``bench/sampler_gpu.py``: LLaMA 3 8B
dimensions, 128,320-entry vocabulary, CLIP ViT-L/14-336, the real projector) but only
``--layers`` decoder layers each, and a VLMaterial-format checkpoint for each (projector in
``base_model.bin``, an r=8 / alpha=32 LoRA on every linear layer of the language model in
``adapter_model.bin``, transformers-4.45 names), then runs ``matfarm model merge`` on each in a
child process and reads the child's peak resident memory (``ru_maxrss``). Peak memory is
linear in the layer count, so two sizes give the per-layer cost and the fixed cost, and the
line at 32 layers is the full model's.

    .venv/bin/python bench/merge_memory.py --layers 1 3      # about 6 GB of disk, a few minutes
"""

from __future__ import annotations

import argparse
import json
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.sampler_gpu import LLAVA, TEXT, VISION, big_processor, big_tokenizer  # noqa: E402
from matfarm.samplers.checkpoint import dtype_arg  # noqa: E402

LINEAR = ("q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj")
FULL_LAYERS = TEXT["num_hidden_layers"]


def build(out: Path, layers: int) -> dict:
    """A random cut-down LLaVA-NeXT (bfloat16) and its VLMaterial checkpoint under ``out``."""
    import torch
    from transformers import CLIPVisionConfig, LlamaConfig, LlavaNextConfig
    from transformers import LlavaNextForConditionalGeneration as Llava

    config = LlavaNextConfig(vision_config=CLIPVisionConfig(**VISION),
                             text_config=LlamaConfig(**{**TEXT, "num_hidden_layers": layers}),
                             **LLAVA)
    torch.manual_seed(0)
    model = Llava._from_config(config, **dtype_arg(torch.bfloat16))
    params = sum(p.numel() for p in model.parameters())
    model.save_pretrained(str(out / "base"))
    big_processor(big_tokenizer()).save_pretrained(str(out / "base"))
    ckpt = out / "ckpt"
    ckpt.mkdir()
    pre = "base_model.model."
    proj = {f"{pre}multi_modal_projector.{k}": v.clone().float()
            for k, v in model.model.multi_modal_projector.state_dict().items()}
    torch.save(proj, ckpt / "base_model.bin")
    lora = {}
    for name, module in model.model.language_model.named_modules():
        if name.rsplit(".", 1)[-1] in LINEAR:
            old = f"{pre}language_model.model.{name}"
            lora[f"{old}.lora_A.weight"] = torch.randn(8, module.in_features) * 0.01
            lora[f"{old}.lora_B.weight"] = torch.randn(module.out_features, 8) * 0.01
    torch.save(lora, ckpt / "adapter_model.bin")
    (ckpt / "adapter_config.json").write_text(json.dumps(
        {"peft_type": "LORA", "r": 8, "lora_alpha": 32, "lora_dropout": 0.05, "bias": "none",
         "target_modules": r"language_model.*\.(" + "|".join(LINEAR) + ")"}))
    weights = sum(f.stat().st_size for f in (out / "base").glob("*.safetensors"))
    return {"params": params, "weights_bytes": weights, "lora_tensors": len(lora)}


def merge_peak(out: Path) -> dict:
    """Run ``matfarm model merge`` in a child; its peak RSS and wall time."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "matfarm.cli", "model", "merge",
                           str(out / "base"), str(out / "ckpt"), "--out", str(out / "merged")],
                          capture_output=True, text=True)
    wall = time.perf_counter() - t
    if proc.returncode != 0:
        raise SystemExit(f"merge failed: {proc.stderr[-2000:]}")
    peak_kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    if peak_kib <= before:
        raise SystemExit("a child before this one had a larger peak: run one size per process")
    return {"peak_rss_bytes": peak_kib * 1024, "merge_s": wall, "stdout": proc.stdout.strip()}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--layers", type=int, nargs="+", default=[1, 3])
    ap.add_argument("--one", type=int, default=None, help=argparse.SUPPRESS)
    ap.add_argument("--results", type=Path, default=ROOT / "bench/results-merge-memory.jsonl")
    args = ap.parse_args()
    if args.one is not None:  # one size, in its own process (ru_maxrss is a high-water mark)
        tmp = Path(tempfile.mkdtemp(prefix="matfarm-merge-mem-"))
        try:
            row = {"layers": args.one, **build(tmp, args.one)}
            row.update(merge_peak(tmp))
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        print(json.dumps(row))
        return 0
    rows = []
    for n in args.layers:
        proc = subprocess.run([sys.executable, __file__, "--one", str(n)], capture_output=True,
                              text=True)
        if proc.returncode != 0:
            print(proc.stderr[-3000:], file=sys.stderr)
            return 1
        rows.append(json.loads(proc.stdout.strip().splitlines()[-1]))
        print(json.dumps(rows[-1]))
    summary = {"part": "summary", "run": time.strftime("%Y-%m-%dT%H:%M:%S")}
    if len(rows) >= 2:
        a, b = rows[0], rows[-1]
        per_layer = (b["peak_rss_bytes"] - a["peak_rss_bytes"]) / (b["layers"] - a["layers"])
        weights_per_layer = (b["weights_bytes"] - a["weights_bytes"]) / (b["layers"] - a["layers"])
        fixed = a["peak_rss_bytes"] - a["layers"] * per_layer
        full = fixed + FULL_LAYERS * per_layer
        full_weights = a["weights_bytes"] + (FULL_LAYERS - a["layers"]) * weights_per_layer
        summary.update(peak_per_layer_bytes=per_layer, weights_per_layer_bytes=weights_per_layer,
                       fixed_bytes=fixed, full_peak_bytes=full, full_weights_bytes=full_weights,
                       full_peak_over_weights=full / full_weights)
    print(json.dumps(summary))
    with args.results.open("a", encoding="utf-8") as f:
        for row in [*rows, summary]:
            f.write(json.dumps(row) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

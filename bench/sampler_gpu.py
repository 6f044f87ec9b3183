# SPDX-License-Identifier: GPL-3.0-or-later
"""GPU check for the sampler: vLLM against the paper's transformers path, on an 8B LLaVA-NeXT.

Nothing is downloaded. The script writes a randomly initialised LLaVA-NeXT with the real
``llava-hf/llama3-llava-next-8b-hf`` configuration (LLaMA 3 8B + CLIP ViT-L/14 at 336 px, the
same pinpoints, a 128,320-entry tokenizer built here with the LLaMA 3 special tokens at their
real ids), then times one job of ``--n`` candidates for one image at the paper's settings
(preset ``paper``: temperature 1.0, top-k 10, top-p 0.9) with every output forced to
``--tokens`` new tokens (2,048: the paper's cap; EOS ignored), so the weights' values do not
matter:

* ``vllm``: one ``LLM.generate`` over the N requests (per-candidate seeds), after a short
  warm-up on a mirrored copy of the image (so the timed image is not already in the prefix
  cache);
* ``hf``: ``generate(do_sample=True)`` on the one input repeated along the batch dimension,
  ``--hf-batch`` rows at a time, as the paper does, for as many batches as ``--hf-budget-s``
  allows (at least one).

Each part runs in its own subprocess (``--part build|vllm|hf``) so that one engine's GPU memory
is gone before the next starts; the main process enforces ``--deadline-s`` over the whole run,
appends one JSON line per part and a summary (against the paper's 2.40 s per sample on an
H100) to ``--results``, and prints a table.

    python bench/sampler_gpu.py                      # on the GPU machine (about 8 minutes)
    .venv/bin/python bench/sampler_gpu.py --tiny     # CPU: the tiny test model, hf part only
    .venv/bin/python bench/sampler_gpu.py --check    # CPU: the 8B config on meta + tokenizer
"""

from __future__ import annotations

import argparse
import gc
import importlib.metadata
import importlib.util
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import matfarm  # noqa: E402

if importlib.util.find_spec("matfarm.samplers") is None:  # a checkout that is not installed
    matfarm.__path__.append(str(ROOT))

from matfarm.samplers.checkpoint import dtype_arg  # noqa: E402
from matfarm.samplers.generation import PRESETS, GenParams, candidate_seed  # noqa: E402
from matfarm.samplers.hf import MODEL_INPUTS  # noqa: E402
from matfarm.samplers.prompts import model_prompt  # noqa: E402
from tests.tiny_llava import TEMPLATE  # noqa: E402

PAPER_S_PER_SAMPLE = 2.40
"""The paper's sampling cost on one H100 (transformers, 2,048-token cap)."""
GOAL = 5.0
"""The target: vLLM at least this many times the paper's throughput."""
HF_RESERVE_S = 150.0
"""Time kept back for the hf part while vLLM runs (load, warm-up, one batch)."""

PINPOINTS = [[336, 672], [672, 336], [672, 672], [1008, 336], [336, 1008]]
FIRST_SPECIAL = 128000
VOCAB = 128320
SPECIAL_IDS = {"<|begin_of_text|>": 128000, "<|end_of_text|>": 128001,
               "<|start_header_id|>": 128006, "<|end_header_id|>": 128007,
               "<|eot_id|>": 128009, "<image>": 128256, "<pad>": 128257}
TEXT = {"hidden_size": 4096, "intermediate_size": 14336, "num_hidden_layers": 32,
        "num_attention_heads": 32, "num_key_value_heads": 8, "rope_theta": 500000.0,
        "rms_norm_eps": 1e-5, "max_position_embeddings": 8192, "vocab_size": VOCAB,
        "bos_token_id": 128000, "eos_token_id": 128009, "pad_token_id": 128257,
        "tie_word_embeddings": False}
VISION = {"hidden_size": 1024, "intermediate_size": 4096, "num_hidden_layers": 24,
          "num_attention_heads": 16, "patch_size": 14, "image_size": 336,
          "projection_dim": 768, "hidden_act": "quick_gelu"}
LLAVA = {"image_token_index": 128256, "projector_hidden_act": "gelu",
         "vision_feature_layer": -2, "vision_feature_select_strategy": "default",
         "image_grid_pinpoints": PINPOINTS, "tie_word_embeddings": False}
MARKER = "bench-spec.json"
"""Written into the work dir: the spec it was built from, and whether the save completed."""


def big_config() -> Any:
    """The ``llama3-llava-next-8b-hf`` configuration, written out."""
    from transformers import CLIPVisionConfig, LlamaConfig, LlavaNextConfig

    return LlavaNextConfig(vision_config=CLIPVisionConfig(**VISION),
                           text_config=LlamaConfig(**TEXT), **LLAVA)


def big_tokenizer() -> Any:
    """A byte-level tokenizer with LLaMA 3's size and special-token ids (no merges), which
    adds BOS to what it encodes, as LLaMA 3's does."""
    from tokenizers import AddedToken, Tokenizer, decoders, models, pre_tokenizers, processors
    from transformers import PreTrainedTokenizerFast

    vocab = {s: i for i, s in enumerate(sorted(pre_tokenizers.ByteLevel.alphabet()))}
    vocab.update({f"<filler{i}>": i for i in range(len(vocab), FIRST_SPECIAL)})
    tok = Tokenizer(models.BPE(vocab=vocab, merges=[]))
    tok.pre_tokenizer = pre_tokenizers.ByteLevel(add_prefix_space=False)
    tok.decoder = decoders.ByteLevel()
    names = {i: name for name, i in SPECIAL_IDS.items()}
    tok.add_special_tokens([
        AddedToken(names.get(i, f"<|reserved_special_token_{i - FIRST_SPECIAL}|>"),
                   special=True, normalized=False) for i in range(FIRST_SPECIAL, VOCAB)])
    bos = "<|begin_of_text|>"
    tok.post_processor = processors.TemplateProcessing(
        single=f"{bos} $A", pair=f"{bos} $A {bos} $B", special_tokens=[(bos, SPECIAL_IDS[bos])])
    return PreTrainedTokenizerFast(tokenizer_object=tok, bos_token="<|begin_of_text|>",
                                   eos_token="<|eot_id|>", pad_token="<pad>",
                                   model_max_length=TEXT["max_position_embeddings"])


def big_processor(tok: Any) -> Any:
    """The LLaVA-NeXT processor at 336 px with the real pinpoints."""
    from transformers import LlavaNextImageProcessor, LlavaNextProcessor

    images = LlavaNextImageProcessor(size={"shortest_edge": 336},
                                     crop_size={"height": 336, "width": 336},
                                     image_grid_pinpoints=PINPOINTS)
    return LlavaNextProcessor(image_processor=images, tokenizer=tok, patch_size=14,
                              vision_feature_select_strategy="default", chat_template=TEMPLATE,
                              image_token="<image>", num_additional_image_tokens=1)


def _versions() -> dict[str, str | None]:
    out = {}
    for name in ("vllm", "transformers", "torch"):
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = None
    return out


def _card() -> str | None:
    import torch

    return torch.cuda.get_device_name(0) if torch.cuda.is_available() else None


def _spec(args: argparse.Namespace) -> dict[str, Any]:
    if args.tiny:
        return {"tiny": True}
    return {"text": TEXT, "vision": VISION, "llava": LLAVA, "vocab": VOCAB, "dtype": "bfloat16"}


def _settings(args: argparse.Namespace) -> dict[str, Any]:
    p = _params(args)
    return {"n": args.n, "tokens": p.max_tokens, "preset": "paper", "temperature": p.temperature,
            "top_k": p.top_k, "top_p": p.top_p, "image": str(args.image),
            "model": "tiny (tests/tiny_llava.py)" if args.tiny else "llama3-llava-next-8b random",
            "hf_batch": args.hf_batch, "hf_budget_s": args.hf_budget_s}


def _params(args: argparse.Namespace) -> GenParams:
    import msgspec

    tokens = args.tokens or (64 if args.tiny else 2048)
    return msgspec.structs.replace(PRESETS["paper"], max_tokens=tokens, ignore_eos=True).check()


# ---------------------------------------------------------------------------------------------
# part: build


def part_build(args: argparse.Namespace) -> dict[str, Any]:
    """Write (or reuse) the model folder."""
    out, spec = args.workdir, _spec(args)
    marker = out / MARKER
    if marker.exists():
        old = json.loads(marker.read_text(encoding="utf-8"))
        if old.get("spec") == spec and old.get("complete"):
            return {"part": "build", "status": "reused", "workdir": str(out), "card": _card()}
        shutil.rmtree(out)
    elif out.exists() and any(out.iterdir()):
        return {"part": "build", "status": f"failed: {out} is not empty and not a bench model "
                "folder; pass another --workdir"}
    out.mkdir(parents=True, exist_ok=True)
    marker.write_text(json.dumps({"spec": spec, "complete": False}), encoding="utf-8")
    t = time.perf_counter()
    row = _build_tiny(out, args.image) if args.tiny else _build_big(out)
    marker.write_text(json.dumps({"spec": spec, "complete": True}), encoding="utf-8")
    size = sum(f.stat().st_size for f in out.glob("*.safetensors"))
    return {"part": "build", "status": "built", "workdir": str(out), "build_s":
            time.perf_counter() - t, "weights_gb": size / 1e9, **row}


def _build_tiny(out: Path, image: Path) -> dict[str, Any]:
    from tests.tiny_llava import build_base

    build_base(out, image.read_bytes(), steps=0)
    return {"card": None}


def _build_big(out: Path) -> dict[str, Any]:
    import torch
    from transformers import LlavaNextForConditionalGeneration

    tok = big_tokenizer()
    t = time.perf_counter()
    with torch.device("cuda"):
        model = LlavaNextForConditionalGeneration._from_config(big_config(),
                                                               **dtype_arg(torch.bfloat16))
    torch.cuda.synchronize()
    init_s = time.perf_counter() - t
    params = sum(p.numel() for p in model.parameters())
    gen = model.generation_config
    gen.bos_token_id, gen.pad_token_id = TEXT["bos_token_id"], TEXT["pad_token_id"]
    gen.eos_token_id = [SPECIAL_IDS["<|end_of_text|>"], SPECIAL_IDS["<|eot_id|>"]]
    t = time.perf_counter()
    model.save_pretrained(str(out))
    big_processor(tok).save_pretrained(str(out))
    _portable_tokenizer_config(out)
    save_s = time.perf_counter() - t
    card = _card()
    del model
    gc.collect()
    torch.cuda.empty_cache()
    return {"card": card, "init_s": init_s, "save_s": save_s, "params": params}


def _portable_tokenizer_config(out: Path) -> None:
    """Name the tokenizer class so transformers 4.x (a vLLM install's pin) loads it too."""
    path = out / "tokenizer_config.json"
    data = json.loads(path.read_text(encoding="utf-8"))
    data["tokenizer_class"] = "PreTrainedTokenizerFast"
    path.write_text(json.dumps(data, indent=2), encoding="utf-8")


# ---------------------------------------------------------------------------------------------
# part: vllm


def part_vllm(args: argparse.Namespace) -> dict[str, Any]:
    """One job of N through vLLM's offline engine."""
    import msgspec

    start = time.perf_counter()
    try:
        import vllm
    except Exception as err:  # a missing or a broken install (say, a torch mismatch)
        return {"part": "vllm", "status": f"skipped: vllm not importable ({err})"}
    from PIL import Image, ImageOps
    from transformers import AutoProcessor

    p = _params(args)
    prompt = model_prompt(AutoProcessor.from_pretrained(str(args.workdir)), "finetuned")
    image = Image.open(args.image).convert("RGB")
    from matfarm.samplers.vllm_backend import (
        VLLMSettings,
        engine_args,
        engine_prompt,
        sampling_params,
    )

    t = time.perf_counter()  # the engine the vllm sampler configures, offline
    llm = vllm.LLM(**engine_args(VLLMSettings(
        model=str(args.workdir), dtype="bfloat16", max_model_len=TEXT["max_position_embeddings"],
        gpu_memory_utilization=args.gpu_memory_utilization)), enforce_eager=args.enforce_eager)
    row = {"part": "vllm", "vllm": vllm.__version__, "startup_s": time.perf_counter() - t,
           "enforce_eager": args.enforce_eager,
           "gpu_memory_utilization": args.gpu_memory_utilization}
    warm = sampling_params(msgspec.structs.replace(p, max_tokens=16), 1)
    t = time.perf_counter()
    llm.generate([engine_prompt(prompt, ImageOps.mirror(image))], warm, use_tqdm=False)
    row["warmup_s"] = time.perf_counter() - t
    row["warmup"] = "16 tokens on the mirrored image (the timed image is not prefix-cached)"
    left = args.deadline_s - (time.perf_counter() - start)
    if left < 30:
        return {**row, "status": f"stopped: {left:.0f} s left after start-up"}
    params = [sampling_params(p, candidate_seed(0, i)) for i in range(args.n)]
    requests = [engine_prompt(prompt, image) for _ in range(args.n)]
    t = time.perf_counter()
    outs = llm.generate(requests, params, use_tqdm=False)
    wall = time.perf_counter() - t
    lengths = [len(o.outputs[0].token_ids) for o in outs]
    ran = list(outs[0].prompt_token_ids)
    row.update(_rates(len(outs), sum(lengths), wall), status="ok", samples_measured=len(outs),
               prompt_tokens=len(ran), prompt_bos=ran.count(TEXT["bos_token_id"]),
               prompt_starts_with_bos=ran[0] == TEXT["bos_token_id"], all_full_length=all(
                   n == p.max_tokens for n in lengths), min_tokens=min(lengths),
               card=_card())
    del llm  # the process ends next, which frees the rest
    gc.collect()
    return row


def _rates(samples: int, tokens: int, wall: float) -> dict[str, float]:
    return {"generate_s": wall, "samples_per_s": samples / wall, "s_per_sample": wall / samples,
            "output_tokens_per_s": tokens / wall, "tokens_per_sample": tokens / samples}


# ---------------------------------------------------------------------------------------------
# part: hf


def part_hf(args: argparse.Namespace) -> dict[str, Any]:
    """The paper's path: transformers ``generate`` on a batch of the repeated input."""
    import torch
    from transformers import AutoProcessor, LlavaNextForConditionalGeneration

    start = time.perf_counter()
    device = "cpu" if args.tiny else "cuda"
    t = time.perf_counter()
    model = LlavaNextForConditionalGeneration.from_pretrained(
        str(args.workdir), **dtype_arg(torch.float32 if args.tiny else torch.bfloat16),
        device_map=device, attn_implementation="sdpa").eval()
    processor = AutoProcessor.from_pretrained(str(args.workdir))
    row = {"part": "hf", "device": device, "dtype": str(model.dtype), "attn": "sdpa",
           "load_s": time.perf_counter() - t}
    inputs = _hf_inputs(processor, args.image, device, model.dtype)
    generate = _hf_generate(model, inputs, _params(args), device)
    t = time.perf_counter()
    generate(1, 4)
    row["warmup_s"] = time.perf_counter() - t
    row["warmup"] = "16 tokens on the mirrored image (the timed image is not prefix-cached)"
    left = args.deadline_s - (time.perf_counter() - start) - 15
    budget = min(args.hf_budget_s, left)
    ids = inputs["input_ids"][0].tolist()
    bos = processor.tokenizer.bos_token_id
    row.update(_hf_batches(generate, args.n, args.hf_batch, budget, _params(args).max_tokens),
               budget_s=budget, batch=args.hf_batch, prompt_tokens=len(ids),
               prompt_bos=ids.count(bos), prompt_starts_with_bos=ids[0] == bos, card=_card())
    return row


def _hf_inputs(processor: Any, image_path: Path, device: str, dtype: Any) -> dict[str, Any]:
    """The hf sampler's inputs: the shared one-BOS prompt, the image expanded by the
    processor."""
    from PIL import Image

    prompt = model_prompt(processor, "finetuned")
    enc = processor(images=Image.open(image_path).convert("RGB"), text=prompt.text,
                    return_tensors="pt", add_special_tokens=False)
    out = {}
    for key, value in enc.items():
        if key in MODEL_INPUTS:
            value = value.to(device)
            out[key] = value.to(dtype) if key == "pixel_values" else value
    return out


def _hf_generate(model: Any, inputs: dict[str, Any], p: GenParams, device: str) -> Any:
    """A function (rows, tokens) -> (seconds, new tokens per row, any early EOS)."""
    import torch

    gen = model.generation_config
    eos = gen.eos_token_id if isinstance(gen.eos_token_id, list) else [gen.eos_token_id]
    pad = gen.pad_token_id if gen.pad_token_id is not None else eos[0]

    def run(rows: int, tokens: int) -> tuple[float, int, bool]:
        batch = {k: v.expand(rows, *v.shape[1:]) for k, v in inputs.items()}
        if device == "cuda":
            torch.cuda.synchronize()
        t = time.perf_counter()
        with torch.inference_mode():
            out = model.generate(**batch, do_sample=True, temperature=p.temperature,
                                 top_k=p.top_k, top_p=p.top_p, max_new_tokens=tokens,
                                 min_new_tokens=tokens, eos_token_id=eos, pad_token_id=pad,
                                 use_cache=True)
        if device == "cuda":
            torch.cuda.synchronize()
        new = out[:, inputs["input_ids"].shape[1]:]
        early = bool(torch.isin(new, torch.tensor(eos, device=new.device)).any())
        return time.perf_counter() - t, new.shape[1], early

    return run


def _hf_batches(generate: Any, n: int, batch: int, budget: float, tokens: int) -> dict:
    """Batches of ``batch`` until N samples or the budget (the first batch always runs)."""
    times: list[float] = []
    done, lengths, early, stop = 0, [], False, "n"
    while done < n:
        rows = min(batch, n - done)
        if times and sum(times) + times[-1] > budget:
            stop = "budget"
            break
        seconds, length, eos = generate(rows, tokens)
        times.append(seconds)
        lengths.append(length)
        early |= eos
        done += rows
    return {**_rates(done, done * tokens, sum(times)), "status": "ok", "samples_measured": done,
            "samples_requested": n, "batches": len(times), "batch_s": times, "stopped_by": stop,
            "all_full_length": all(x == tokens for x in lengths) and not early}


# ---------------------------------------------------------------------------------------------
# the driver


def _spawn(part: str, timeout: float) -> dict[str, Any]:
    """Run ``--part part`` in its own process group; its JSON row, or why there is none."""
    with tempfile.TemporaryDirectory() as tmp:
        row_file = Path(tmp) / "row.json"
        cmd = [sys.executable, str(Path(__file__).resolve()), *sys.argv[1:], "--part", part,
               "--part-json", str(row_file), "--deadline-s", f"{max(timeout - 10, 1):.0f}"]
        proc = subprocess.Popen(cmd, start_new_session=True)
        status = None
        try:
            rc = proc.wait(timeout=timeout)
            status = None if rc == 0 else f"failed: exit status {rc}"
        except subprocess.TimeoutExpired:
            status = f"timeout: killed after {timeout:.0f} s (deadline)"
        finally:
            _kill_group(proc)
        if row_file.exists():
            return json.loads(row_file.read_text(encoding="utf-8"))
        return {"part": part, "status": status or "failed: no result written"}


def _kill_group(proc: subprocess.Popen) -> None:
    """End the part's process group (and whatever it left, such as an engine process)."""
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait()


def _drive(args: argparse.Namespace) -> list[dict[str, Any]]:
    deadline = time.monotonic() + args.deadline_s
    rows = [_spawn("build", args.deadline_s)]
    if not rows[0].get("status", "").startswith(("built", "reused")):
        return rows
    if args.tiny:
        rows.append({"part": "vllm", "status": "skipped: --tiny runs the transformers part only"})
    elif importlib.util.find_spec("vllm") is None:
        rows.append({"part": "vllm", "status": "skipped: vllm not installed"})
    else:
        left = deadline - time.monotonic() - HF_RESERVE_S
        rows.append(_spawn("vllm", left) if left > 60 else
                    {"part": "vllm", "status": f"skipped: {left:.0f} s left before the hf part"})
    left = deadline - time.monotonic()
    rows.append(_spawn("hf", left) if left > 30 else
                {"part": "hf", "status": f"skipped: {left:.0f} s left"})
    return rows


def _summary(rows: list[dict[str, Any]], args: argparse.Namespace) -> dict[str, Any]:
    by = {r["part"]: r for r in rows}
    v = by.get("vllm", {}).get("samples_per_s") if by.get("vllm", {}).get("status") == "ok" \
        else None
    h = by.get("hf", {}).get("samples_per_s") if by.get("hf", {}).get("status") == "ok" else None
    paper = 1 / PAPER_S_PER_SAMPLE
    out = {"part": "summary", "paper_s_per_sample": PAPER_S_PER_SAMPLE,
           "paper_samples_per_s": paper, "vllm_samples_per_s": v, "hf_samples_per_s": h,
           "vllm_over_hf": v / h if v and h else None, "vllm_over_paper": v / paper if v else None,
           "hf_over_paper": h / paper if h else None, "goal": f"vllm >= {GOAL:g}x paper",
           "goal_met": v / paper >= GOAL if v else None}
    if args.tiny:
        out["note"] = "tiny model on the CPU: checks the plumbing; the ratios mean nothing"
    return out


def _table(rows: list[dict[str, Any]], summary: dict[str, Any]) -> None:
    print(f"\n{'part':<14}{'samples':>12}{'s/sample':>10}{'samples/s':>11}{'tok/s':>9}  status")
    for r in rows:
        if r["part"] == "build":
            continue
        if r.get("status") == "ok":
            got = f"{r['samples_measured']}/{r.get('samples_requested', r['samples_measured'])}"
            print(f"{r['part']:<14}{got:>12}{r['s_per_sample']:>10.3f}"
                  f"{r['samples_per_s']:>11.3f}{r['output_tokens_per_s']:>9.0f}  ok")
        else:
            print(f"{r['part']:<14}{'-':>12}{'-':>10}{'-':>11}{'-':>9}  {r.get('status')}")
    print(f"{'paper (H100)':<14}{'-':>12}{PAPER_S_PER_SAMPLE:>10.3f}"
          f"{summary['paper_samples_per_s']:>11.3f}{'-':>9}  reference")
    for key in ("vllm_over_hf", "vllm_over_paper", "hf_over_paper"):
        value = summary[key]
        print(f"{key}: " + (f"{value:.2f}x" if value else "n/a"))
    met = summary["goal_met"]
    print(f"goal ({summary['goal']}): " + ("n/a" if met is None else "met" if met else "NOT met"))
    if "note" in summary:
        print(summary["note"])


def _check() -> dict[str, Any]:
    """CPU check of the 8B pieces: config on the meta device, tokenizer, prompt length."""
    import torch
    from PIL import Image
    from transformers import LlavaNextForConditionalGeneration

    t = time.perf_counter()
    tok = big_tokenizer()
    tok_s = time.perf_counter() - t
    with torch.device("meta"):
        model = LlavaNextForConditionalGeneration._from_config(big_config(),
                                                               **dtype_arg(torch.bfloat16))
    processor = big_processor(tok)
    prompt = model_prompt(processor, "finetuned")
    enc = processor(images=Image.open(ROOT / "examples/images/brick_variant.jpg").convert("RGB"),
                    text=prompt.text, return_tensors="pt", add_special_tokens=False)
    ids = {name: tok.convert_tokens_to_ids(name) for name in SPECIAL_IDS}
    return {"params": sum(p.numel() for p in model.parameters()), "tokenizer_len": len(tok),
            "tokenizer_s": tok_s, "special_ids_ok": ids == SPECIAL_IDS, "special_ids": ids,
            "prompt_tokens_512px": enc["input_ids"].shape[1],
            "image_tokens_512px": int((enc["input_ids"] == LLAVA["image_token_index"]).sum()),
            "vllm_prompt_tokens": len(prompt.token_ids),
            "bos_in_vllm_prompt": prompt.token_ids.count(TEXT["bos_token_id"]),
            "bos_added_by_tokenizer": tok("x")["input_ids"][0] == TEXT["bos_token_id"],
            "prompt": prompt.text}


PARTS = {"build": part_build, "vllm": part_vllm, "hf": part_hf}


def _args() -> argparse.Namespace:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=50, help="candidates in the job")
    ap.add_argument("--tokens", type=int, default=None,
                    help="new tokens per sample (default 2048; 64 with --tiny)")
    ap.add_argument("--hf-batch", type=int, default=10)
    ap.add_argument("--hf-budget-s", type=float, default=200.0)
    ap.add_argument("--deadline-s", type=float, default=540.0, help="for the whole run")
    ap.add_argument("--image", type=Path, default=ROOT / "examples/images/brick_variant.jpg")
    ap.add_argument("--workdir", type=Path, default=None,
                    help="model folder (default /tmp/matfarm-bench-model, -tiny with --tiny)")
    ap.add_argument("--results", type=Path, default=ROOT / "bench/results-sampler-gpu.jsonl")
    ap.add_argument("--gpu-memory-utilization", type=float, default=0.85)
    ap.add_argument("--enforce-eager", action="store_true", help="vLLM without CUDA graphs")
    ap.add_argument("--tiny", action="store_true",
                    help="the tiny test model on the CPU, transformers part only")
    ap.add_argument("--check", action="store_true",
                    help="build the 8B config on the meta device and the tokenizer; print")
    ap.add_argument("--part", choices=sorted(PARTS), help=argparse.SUPPRESS)
    ap.add_argument("--part-json", type=Path, default=None, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.workdir is None:
        args.workdir = Path("/tmp/matfarm-bench-tiny" if args.tiny else "/tmp/matfarm-bench-model")
    return args


def _append(path: Path, rows: list[dict[str, Any]]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("a", encoding="utf-8") as f:
        for row in rows:
            f.write(json.dumps(row) + "\n")


def main() -> int:
    """Drive the parts (or run one, in a subprocess); see the module docstring."""
    args = _args()
    if args.part:
        try:
            row = PARTS[args.part](args)
        except Exception as err:  # recorded as the part's result; the traceback goes to stderr
            traceback.print_exc()
            row = {"part": args.part, "status": f"failed: {type(err).__name__}: {err}"[:800]}
        if args.part_json:
            args.part_json.write_text(json.dumps(row), encoding="utf-8")
        else:
            print(json.dumps(row))
        return 0
    if args.check:
        print(json.dumps(_check(), indent=2))
        return 0
    import torch

    if not args.tiny and not torch.cuda.is_available():
        print("sampler_gpu: no CUDA GPU here. This check needs one (an H100); use --tiny for the "
              "CPU plumbing check or --check for the 8B config check.", file=sys.stderr)
        return 2
    common = {"run": time.strftime("%Y-%m-%dT%H:%M:%S"), "tiny": args.tiny, **_versions(),
              "settings": _settings(args)}
    rows = _drive(args)
    summary = _summary(rows, args)
    card = next((r["card"] for r in rows if r.get("card")), None)
    lines = [{**common, **r, "card": r.get("card") or card} for r in rows]
    lines.append({**common, "card": card, **summary})
    _append(args.results, lines)
    for line in lines:
        print(json.dumps(line))
    _table(rows, summary)
    return 0 if any(r.get("status") == "ok" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())

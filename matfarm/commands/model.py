# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm model merge BASE CHECKPOINT --out DIR [--lora-out DIR2] [--dtype D]``.

Merge a VLMaterial fine-tune (``base_model.bin``: the trained projector; ``adapter_model.bin``
with ``adapter_config.json``: the LoRA) into its base LLaVA-NeXT and write a plain
transformers checkpoint (weights, config, processor, and ``matfarm-merge.json`` with the
input files' SHA-256) that the ``hf``, ``vllm`` and ``openai`` (``vllm serve``) backends
serve. With ``--lora-out``, DIR gets the base with only the projector merged and DIR2 the
LoRA alone in peft format, for vLLM builds that take LoRA on LLaVA-NeXT.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from matfarm.errors import MatfarmError


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="model checkpoints (merge a VLMaterial fine-tune)",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    actions = p.add_subparsers(dest="action", required=True)
    m = actions.add_parser("merge", help="merge projector + LoRA into a plain checkpoint")
    m.add_argument("base", type=Path, metavar="BASE", help="base LLaVA-NeXT folder")
    m.add_argument("checkpoint", type=Path, metavar="CHECKPOINT",
                   help="VLMaterial checkpoint folder")
    m.add_argument("--out", type=Path, required=True, metavar="DIR")
    m.add_argument("--lora-out", type=Path, default=None, metavar="DIR2",
                   help="keep the LoRA separate (vLLM's LoRA path)")
    m.add_argument("--dtype", default="auto", help="weights dtype (auto: the base's)")


def run(args: argparse.Namespace) -> int:
    """0 on success, 2 on unusable input."""
    from matfarm.samplers.checkpoint import merge, split_for_vllm

    try:
        if args.out.exists() and any(args.out.iterdir()):
            raise MatfarmError(f"{args.out}: exists and is not empty")
        if args.lora_out is not None:
            report = split_for_vllm(args.base, args.checkpoint, args.out, args.lora_out,
                                    args.dtype)
        else:
            report = merge(args.base, args.checkpoint, args.out, args.dtype)
    except MatfarmError as err:
        sys.stderr.write(f"matfarm model merge: {err}\n")
        return 2
    sys.stdout.write(f"projector tensors: {report.projector_tensors}\n"
                     f"LoRA layers: {report.lora_pairs} (scale {report.scale:g})\n"
                     f"written: {args.out}"
                     + (f" and {args.lora_out}\n" if args.lora_out else "\n"))
    return 0

# SPDX-License-Identifier: GPL-3.0-or-later
"""The hf backend's loading path under the oldest releases pyproject.toml allows.

Run by ``tests/integration/test_floors.py`` with the floor releases (``scripts/floors.txt``,
installed by ``scripts/setup.sh --test`` into ``.floors/``) first on ``sys.path``: builds the
tiny LLaVA-NeXT, trains a LoRA checkpoint for a few steps (peft), loads the base in bfloat16
(``from_pretrained`` must honour the dtype), merges the checkpoint, builds the one-BOS prompt
and generates a few tokens with the ``hf`` sampler. Prints one JSON line.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(1, str(ROOT))


def main() -> None:
    import accelerate
    import peft
    import torch
    import transformers

    from matfarm.jobs.inputs import prepare_input
    from matfarm.samplers.checkpoint import apply_checkpoint, load_base
    from matfarm.samplers.generation import GenParams
    from matfarm.samplers.hf import HFSampler, HFSettings
    from tests import tiny_llava

    torch.set_num_threads(1)
    image = prepare_input(ROOT / "examples" / "images" / "brick_variant.jpg")
    with tempfile.TemporaryDirectory() as tmp:
        base = tiny_llava.build_base(Path(tmp) / "base", image, steps=0)
        _, loss = tiny_llava.train_checkpoint(base, image, Path(tmp) / "ckpt", steps=2)
        model, _ = load_base(base, "bfloat16")
        report = apply_checkpoint(model, Path(tmp) / "ckpt")
        sampler = HFSampler(HFSettings(model=str(base), adapter=str(Path(tmp) / "ckpt"),
                                       params=GenParams(max_tokens=4), device="cpu"))
        ids = sampler._inputs(image, 1)["input_ids"][0].tolist()
        out = sampler.generate(image, [1, 2])
    print(json.dumps({
        "versions": {m.__name__: m.__version__ for m in (transformers, peft, accelerate)},
        "bf16_dtype": str(model.dtype), "lora_pairs": report.lora_pairs, "loss": loss,
        "bos_count": ids.count(sampler.tokenizer.bos_token_id), "bos_first":
        ids[0] == sampler.tokenizer.bos_token_id, "responses": len(out)}))


if __name__ == "__main__":
    main()

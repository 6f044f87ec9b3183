# SPDX-License-Identifier: GPL-3.0-or-later
"""A tiny LLaVA-NeXT built and trained here, for testing the model samplers without downloads.

:func:`build_base` writes a randomly initialised LLaVA-NeXT (a 2-layer LLaMA, a 2-layer CLIP
tower at 56 px, a byte-level BPE tokenizer trained on the responses below that adds BOS by
default as LLaMA 3's does, a LLaMA-3-style chat template that writes BOS too) as a transformers
folder. :func:`train_checkpoint` then teaches it, through a
peft LoRA (r=8, alpha=32, every linear layer of the language model) and a trainable
projector, to answer the fine-tuning prompt with a fixed mixture of responses (the base is
first trained in full on the same responses at other frequencies, standing in for a
pretrained model that can already write code), and writes the
result in the VLMaterial release format: ``base_model.bin`` (projector, transformers-4.45
names under ``base_model.model.``), ``adapter_model.bin`` and ``adapter_config.json`` (the
same old names). Sampled at temperature 1, the model answers with roughly the mixture's
frequencies, so most of its outputs are invalid in known ways.
"""

from __future__ import annotations

import json
from pathlib import Path

SPECIALS = ["<|begin_of_text|>", "<|end_of_text|>", "<|start_header_id|>", "<|end_header_id|>",
            "<|eot_id|>", "<image>", "<pad>"]
TEMPLATE = (
    "{{ bos_token }}{% for m in messages %}<|start_header_id|>{{ m['role'] }}<|end_header_id|>"
    "\n\n{% if m['content'] is string %}{{ m['content'] }}{% else %}"
    "{% for c in m['content'] %}{% if c['type'] == 'image' %}<image>\n{% endif %}{% endfor %}"
    "{% for c in m['content'] %}{% if c['type'] == 'text' %}{{ c['text'] }}{% endif %}"
    "{% endfor %}{% endif %}<|eot_id|>{% endfor %}"
    "{% if add_generation_prompt %}<|start_header_id|>assistant<|end_header_id|>\n\n{% endif %}")
PINPOINTS = [[56, 56], [56, 112], [112, 56], [112, 112]]
LINEAR = ("q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj")

VALID = """import bpy

def shader_material(material):
    nodes = material.node_tree.nodes
    out = nodes.new('ShaderNodeOutputMaterial')
    noise = nodes.new('ShaderNodeTexNoise')
    material.node_tree.links.new(noise.outputs[1], out.inputs[0])
"""
UNKNOWN_NODE = VALID.replace("ShaderNodeTexNoise", "ShaderNodeNope")
RESPONSES = [  # (response, the outcome it must lead to)
    (f"```python\n{VALID}```", "valid"),
    ("Sorry, I can not describe that material in code.", "syntax"),
    ("```python\nimport os\nos.system('echo hi')\n```", "policy"),
    ("def shader_material(material)\n    pass\n", "syntax"),
    (f"```python\n{UNKNOWN_NODE}```", "runtime"),
]
MIXTURE = (3, 2, 2, 2, 1)
"""Copies of each response in the adapter's training batch (30 % valid)."""
BASE_MIXTURE = (1, 5, 1, 2, 1)
"""Copies in the base model's training batch (10 % valid)."""


def _tokenizer():
    from tokenizers import Tokenizer, decoders, models, pre_tokenizers, processors, trainers
    from transformers import PreTrainedTokenizerFast

    tok = Tokenizer(models.BPE())
    tok.pre_tokenizer = pre_tokenizers.ByteLevel(add_prefix_space=False)
    tok.decoder = decoders.ByteLevel()
    # A fixed corpus (not the shipped library, which grows): the same tokenizer, so the same
    # seeded samples, whatever materials are added.
    texts = [r for r, _ in RESPONSES] * 4
    tok.train_from_iterator(texts, trainers.BpeTrainer(
        vocab_size=2000, special_tokens=SPECIALS,
        initial_alphabet=pre_tokenizers.ByteLevel.alphabet()))
    bos = SPECIALS[0]  # LLaMA 3: the tokenizer puts BOS before every text it encodes
    tok.post_processor = processors.TemplateProcessing(
        single=f"{bos} $A", pair=f"{bos} $A {bos} $B",
        special_tokens=[(bos, tok.token_to_id(bos))])
    return PreTrainedTokenizerFast(tokenizer_object=tok, bos_token=SPECIALS[0],
                                   eos_token="<|eot_id|>", pad_token="<pad>")


def build_base(out: Path, image_jpeg: bytes, steps: int = 100, seed: int = 0) -> Path:
    """Write the tiny LLaVA-NeXT (model + processor) to ``out``: random, then trained in full
    for ``steps`` on :data:`BASE_MIXTURE` (``steps=0``: random)."""
    import torch
    from transformers import (
        CLIPVisionConfig,
        LlamaConfig,
        LlavaNextConfig,
        LlavaNextForConditionalGeneration,
        LlavaNextImageProcessor,
        LlavaNextProcessor,
    )

    tok = _tokenizer()
    images = LlavaNextImageProcessor(size={"shortest_edge": 56},
                                     crop_size={"height": 56, "width": 56},
                                     image_grid_pinpoints=PINPOINTS)
    processor = LlavaNextProcessor(image_processor=images, tokenizer=tok, patch_size=14,
                                   vision_feature_select_strategy="default",
                                   chat_template=TEMPLATE, image_token="<image>",
                                   num_additional_image_tokens=1)
    config = LlavaNextConfig(
        vision_config=CLIPVisionConfig(hidden_size=32, intermediate_size=64,
                                       num_hidden_layers=2, num_attention_heads=2,
                                       image_size=56, patch_size=14, projection_dim=32),
        text_config=LlamaConfig(hidden_size=64, intermediate_size=128, num_hidden_layers=2,
                                num_attention_heads=4, num_key_value_heads=2,
                                vocab_size=len(tok), max_position_embeddings=4096,
                                bos_token_id=tok.bos_token_id, eos_token_id=tok.eos_token_id,
                                pad_token_id=tok.pad_token_id),
        image_token_index=tok.convert_tokens_to_ids("<image>"), image_grid_pinpoints=PINPOINTS,
        vision_feature_layer=-1, vision_feature_select_strategy="default")
    torch.manual_seed(seed)
    model = LlavaNextForConditionalGeneration(config).eval()
    model.generation_config.eos_token_id = tok.eos_token_id
    model.generation_config.pad_token_id = tok.pad_token_id
    if steps:
        _fit(model, list(model.parameters()), _batch(processor, image_jpeg, BASE_MIXTURE),
             steps, 3e-3)
    out.mkdir(parents=True, exist_ok=True)
    model.save_pretrained(str(out))
    processor.save_pretrained(str(out))
    return out


def _old_name(name: str) -> str:
    """A current LLaVA-NeXT module path as transformers 4.45 wrote it."""
    for new, old in (("model.language_model.", "language_model.model."),
                     ("model.multi_modal_projector.", "multi_modal_projector."),
                     ("lm_head.", "language_model.lm_head.")):
        if name.startswith(new):
            return old + name[len(new):]
    return name


def _batch(processor, image_jpeg: bytes, mixture: tuple[int, ...]) -> dict:
    """The fine-tuning prompt with the image, each response ``mixture[j]`` times."""
    import io

    import torch
    from PIL import Image

    from matfarm.samplers.prompts import model_prompt

    tok = processor.tokenizer
    prompt = model_prompt(processor, "finetuned").text  # one BOS, as the samplers send it
    image = Image.open(io.BytesIO(image_jpeg)).convert("RGB")
    enc = processor(images=image, text=prompt, return_tensors="pt", add_special_tokens=False)
    plen = enc["input_ids"].shape[1]
    answers = [tok(r, add_special_tokens=False)["input_ids"] + [tok.eos_token_id]
               for (r, _), copies in zip(RESPONSES, mixture, strict=True) for _ in range(copies)]
    ids = torch.full((len(answers), plen + max(len(a) for a in answers)), tok.pad_token_id)
    labels = torch.full_like(ids, -100)
    mask = torch.zeros_like(ids)
    for row, answer in enumerate(answers):
        end = plen + len(answer)
        ids[row, :plen] = enc["input_ids"][0]
        ids[row, plen:end] = labels[row, plen:end] = torch.tensor(answer)
        mask[row, :end] = 1
    rows = len(answers)
    return {"input_ids": ids, "attention_mask": mask, "labels": labels,
            "pixel_values": enc["pixel_values"].expand(rows, *enc["pixel_values"].shape[1:]),
            "image_sizes": enc["image_sizes"].expand(rows, 2)}


def _fit(model, params: list, batch: dict, steps: int, lr: float) -> float:
    """``steps`` of AdamW on ``params`` over ``batch``; the last loss."""
    import torch

    opt = torch.optim.AdamW(params, lr=lr)
    model.train()
    for _ in range(steps):
        loss = model(**batch).loss
        opt.zero_grad()
        loss.backward()
        opt.step()
    model.eval()
    return float(loss.detach())


def train_checkpoint(base: Path, image_jpeg: bytes, out: Path, steps: int = 40,
                     seed: int = 0):
    """Train :data:`MIXTURE` into a LoRA + projector and write it in the VLMaterial format.

    Returns (the trained peft model, for comparisons with a merge of the written files; the
    last training loss).
    """
    import torch
    from peft import LoraConfig, get_peft_model, get_peft_model_state_dict

    from matfarm.samplers.checkpoint import load_base

    torch.manual_seed(seed)
    model, processor = load_base(base, "float32")
    lora = LoraConfig(r=8, lora_alpha=32, lora_dropout=0.0,
                      target_modules=r".*language_model.*\.(" + "|".join(LINEAR) + ")")
    peft_model = get_peft_model(model, lora)
    projector = peft_model.base_model.model.model.multi_modal_projector
    for p in projector.parameters():
        p.requires_grad_(True)
    loss = _fit(peft_model, [p for p in peft_model.parameters() if p.requires_grad],
                _batch(processor, image_jpeg, MIXTURE), steps, 3e-3)
    out.mkdir(parents=True, exist_ok=True)
    prefix = "base_model.model."
    proj = {prefix + _old_name(f"model.multi_modal_projector.{k}"): v.detach().clone()
            for k, v in projector.state_dict().items()}
    torch.save(proj, out / "base_model.bin")
    adapter = {prefix + _old_name(k[len(prefix):]): v.detach().clone()
               for k, v in get_peft_model_state_dict(peft_model).items()}
    torch.save(adapter, out / "adapter_model.bin")
    config = {"peft_type": "LORA", "task_type": "CASUAL_LM", "r": 8, "lora_alpha": 32,
              "lora_dropout": 0.05, "bias": "none", "use_rslora": False,
              "target_modules": r"language_model.*\.(" + "|".join(LINEAR) + ")",
              "base_model_name_or_path": "llava-hf/llama3-llava-next-8b-hf"}
    (out / "adapter_config.json").write_text(json.dumps(config, indent=2), encoding="utf-8")
    return peft_model, loss

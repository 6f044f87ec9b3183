# SPDX-License-Identifier: GPL-3.0-or-later
"""The prompts VLMaterial-style models are asked with (REFERENCE.md 7.2), and the conversations.

These strings are part of a model's interface: a fine-tuned model only ever saw
:data:`FINETUNED` (one user turn, the image, no system message), so it is asked exactly that.
:data:`ZERO_SHOT` replaces it for base models (the paper's ``SYSTEM_PROMPT_LLAVA``), and
:data:`GPT` is the paper's prompt for GPT-style baselines (``SYSTEM_PROMPT_GPT``), sent as a
system message. Prompt names: ``finetuned``, ``zero-shot``, ``gpt``.

:func:`model_prompt` turns a prompt into what the local backends (``hf``, ``vllm``) give the
model: the processor's chat template over :func:`conversation` with the generation prompt, as a
text that begins with exactly one BOS and the token ids of that text (special tokens never added
by the tokenizer, the image placeholder not yet expanded). ``hf`` hands the text to the
processor, which expands the placeholder; ``vllm`` hands the ids to the engine, which expands it
the same way. Either way the model sees the sequence it was trained on: one BOS, never the
template's BOS plus the tokenizer's.
"""

from __future__ import annotations

from typing import Any

import msgspec

from matfarm.errors import ConfigError, InputError

FINETUNED = ("Write a Python function with Blender API to create a material node graph for"
             " this image.")

_TEMPLATE = """Code template:
```python
import bpy

def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links

    # Create nodes
    # YOUR CODE HERE

    # Create links to connect nodes
    # YOUR CODE HERE

    # Set parameters for each node
    # YOUR CODE HERE
```
"""

ZERO_SHOT = (
    "Write a Python function `shader_material` that creates a Blender procedural material to"
    " match the appearance of the image when rendered on a flat surface. Use the code template"
    " below and exclude any explanation. Make sure your code executes correctly in Blender"
    " 3.3.\n\n" + _TEMPLATE + "\n")

GPT = (
    "You are familiar with creating procedural materials using Blender's Python API. You will"
    " be given an image that describes a material appearance. Your task is to write a Python"
    " function `shader_material` that creates a Blender procedural material to match the"
    " appearance of the image when rendered on a flat surface. Write your code following the"
    " guidelines below.\n\n" + _TEMPLATE + "\nRules:\n"
    "1. Create no more than 30 nodes.\n"
    "2. Make sure your code can be correctly executed in Blender 3.3. Refer to the Blender"
    " Python API documentation for valid node types and parameters.\n"
    "3. Simply reply with code. Exclude any additional text or explanations.\n")

PROMPTS = {"finetuned": FINETUNED, "zero-shot": ZERO_SHOT, "gpt": GPT}


def check_prompt(name: str) -> str:
    """``name`` if it is a known prompt; InputError otherwise."""
    if name not in PROMPTS:
        raise InputError(f"unknown prompt {name!r} (known: {', '.join(PROMPTS)})")
    return name


def conversation(name: str) -> list[dict[str, Any]]:
    """The chat as a processor's chat template takes it (the image as a placeholder item).

    ``finetuned`` and ``zero-shot``: one user turn, text item then image item, as in training.
    ``gpt``: the prompt as a system message and a user turn holding only the image.
    """
    check_prompt(name)
    if name == "gpt":
        return [{"role": "system", "content": [{"type": "text", "text": GPT}]},
                {"role": "user", "content": [{"type": "image"}]}]
    return [{"role": "user", "content": [{"type": "text", "text": PROMPTS[name]},
                                         {"type": "image"}]}]


def openai_messages(name: str, image_url: str) -> list[dict[str, Any]]:
    """The same chat in the OpenAI chat-completions format, the image as ``image_url``."""
    image = {"type": "image_url", "image_url": {"url": image_url}}
    check_prompt(name)
    if name == "gpt":
        return [{"role": "system", "content": GPT}, {"role": "user", "content": [image]}]
    return [{"role": "user", "content": [{"type": "text", "text": PROMPTS[name]}, image]}]


class ModelPrompt(msgspec.Struct, frozen=True, kw_only=True):
    """A prompt as the local backends send it (see the module docstring)."""

    text: str
    """The rendered chat template, starting with BOS where the tokenizer has one; tokenise it
    with ``add_special_tokens=False``."""
    token_ids: list[int]
    """``text`` tokenised: exactly one BOS, first; one image placeholder token per image."""


def model_prompt(processor: Any, name: str) -> ModelPrompt:
    """The prompt ``name`` for a transformers processor (chat template + tokenizer).

    ConfigError when the template puts BOS anywhere but at the start (or more than once).
    """
    text = processor.apply_chat_template(conversation(name), add_generation_prompt=True)
    tok = processor.tokenizer
    bos = tok.bos_token
    if bos and not text.startswith(bos):
        text = bos + text  # what a LLaMA tokenizer's add_special_tokens would have put there
    ids = list(tok(text, add_special_tokens=False)["input_ids"])
    check_bos(ids, tok.bos_token_id)
    return ModelPrompt(text=text, token_ids=ids)


def check_bos(ids: list[int], bos_id: int | None) -> list[int]:
    """``ids`` if they begin with the one BOS they hold (or ``bos_id`` is None); ConfigError
    otherwise."""
    if bos_id is None:
        return ids
    count = ids.count(bos_id)
    if count != 1 or ids[0] != bos_id:
        where = "not first" if count == 1 else f"{count} times"
        raise ConfigError(f"the prompt holds BOS (id {bos_id}) {where}: the chat template and"
                          " the tokenizer disagree about who adds it")
    return ids

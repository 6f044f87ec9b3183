# SPDX-License-Identifier: GPL-3.0-or-later
"""Response -> program extraction on real-looking responses, typed rejections, the prompts and
the sampling presets."""

from __future__ import annotations

import hashlib

import pytest

from matfarm.errors import ConfigError, InputError
from matfarm.samplers import prompts
from matfarm.samplers.extract import response_to_code, screen
from matfarm.samplers.generation import PRESETS, candidate_seed, gen_params
from matfarm.samplers.registry import ModelChoice
from tests.builders import noise_program

PROGRAM = noise_program(4.0)


@pytest.mark.parametrize("response", [
    f"```python\n{PROGRAM}```",
    f"```python\n{PROGRAM}```\n",
    f"Here is the material:\n\n```python\n{PROGRAM}```\nIt uses a noise texture.",
    f"```\n{PROGRAM}```",
    f"python\n{PROGRAM}",  # no fence: kept as is, so the tag stays and the code follows it
    PROGRAM,
    f"  \n```python\n{PROGRAM}```\n```python\nprint('second block')\n```",
])
def test_extraction_finds_the_program(response):
    code = response_to_code(response)
    if response.startswith("python"):
        assert code.startswith("python\n")  # the paper drops the tag only after a fence
        return
    assert code.strip() == PROGRAM.strip()
    assert screen(0, response, "test").rejected is None


def test_an_unclosed_fence_keeps_the_rest():
    truncated = f"```python\n{PROGRAM}"[:-40]
    assert response_to_code(truncated) == truncated[len("```python"):]


@pytest.mark.parametrize("response, kind, words", [
    ("I'm sorry, I can't help with that.", "syntax", "line 1"),
    ("```python\n```", "syntax", "no program"),
    ("", "syntax", "no program"),
    ("```python\nimport os\nos.system('rm -rf /')\n```", "policy", "os"),
    ("```python\nimport bpy\nbpy.ops.wm.quit_blender()\n```", "policy", ""),
    ("```python\ndef shader_material(m):\n    open('/etc/passwd')\n```", "policy", "open"),
    ("```python\ndef shader_material(m)\n    pass\n```", "syntax", ""),
])
def test_typed_rejections(response, kind, words):
    cand = screen(3, response, "test")
    assert cand.error_kind == kind and cand.rejected and words in cand.rejected
    assert cand.index == 3 and cand.response == response


def test_a_truncated_response_says_it_hit_the_token_limit():
    response = f"```python\n{PROGRAM}"
    cut = response.index("'ShaderNodeOutput") + 8  # inside a string literal
    cand = screen(0, response[:cut], "test", finish="length")
    assert cand.error_kind == "syntax" and "token limit" in cand.rejected


def test_prompts_are_the_papers_strings():
    # Digests of the exact strings in REFERENCE.md 7.2 (part of the model interface).
    digests = {name: hashlib.sha256(text.encode()).hexdigest()[:16]
               for name, text in prompts.PROMPTS.items()}
    assert digests == {"finetuned": "3bf396dc4082c58f", "zero-shot": "f5e8cb483b536691",
                       "gpt": "0ec7c2aa0c7bdbab"}
    assert prompts.ZERO_SHOT.endswith("```\n\n") and prompts.GPT.endswith("explanations.\n")
    fine = prompts.conversation("finetuned")
    assert [m["role"] for m in fine] == ["user"]
    assert [c["type"] for c in fine[0]["content"]] == ["text", "image"]
    assert [m["role"] for m in prompts.conversation("gpt")] == ["system", "user"]
    with pytest.raises(InputError):
        prompts.conversation("friendly")


def test_sampling_presets_and_overrides():
    assert (PRESETS["paper"].temperature, PRESETS["paper"].top_k, PRESETS["paper"].top_p,
            PRESETS["paper"].max_tokens) == (1.0, 10, 0.9, 2048)
    assert (PRESETS["released"].temperature, PRESETS["released"].top_k) == (0.6, 50)
    assert gen_params("paper", temperature=0.2, max_tokens=64).temperature == 0.2
    for bad in ({"top_p": 0.0}, {"temperature": -1.0}, {"max_tokens": 0}, {"top_k": -2}):
        with pytest.raises(InputError):
            gen_params("paper", **bad)
    seeds = {candidate_seed(0, i) for i in range(1000)}
    assert len(seeds) == 1000 and candidate_seed(1, 0) != candidate_seed(0, 0)
    assert candidate_seed(7, 3) == candidate_seed(7, 3) < 2 ** 31


def test_model_choices():
    assert ModelChoice(sampler="openai").prompt_name == "gpt"
    assert ModelChoice(sampler="hf", model="m").prompt_name == "finetuned"
    with pytest.raises(InputError, match="model folder"):
        ModelChoice(sampler="vllm").check()
    with pytest.raises(InputError, match="adapter"):
        ModelChoice(sampler="openai", adapter="x").check()
    with pytest.raises(InputError, match="sampler must be"):
        ModelChoice(sampler="gpt5").check()


def test_a_prompt_must_hold_one_bos_first():
    assert prompts.check_bos([7, 3, 4], 7) == [7, 3, 4]
    assert prompts.check_bos([3, 4], None) == [3, 4]  # a tokenizer without BOS
    for ids, words in (([7, 7, 3], "2 times"), ([3, 7, 4], "not first"), ([3, 4], "0 times")):
        with pytest.raises(ConfigError, match=words):
            prompts.check_bos(ids, 7)

# SPDX-License-Identifier: GPL-3.0-or-later
"""Token counting for the training budget, and the paper's float rounding."""

from __future__ import annotations

import pytest

from matfarm.materials.library import entries
from matfarm.materials.tokens import EstimatedCounter, token_counter
from matfarm.materials.transpile import paper_round, vl_literal


@pytest.mark.parametrize(("value", "expected"), [
    (12.3456, 12.3), (123.45, 123.0), (1234.5, 1230.0), (0.9999, 1.0), (0.0004, 0.0),
    (0.0123, 0.012), (0.3100000023841858, 0.31), (0.0005, 0.001), (-0.0005, -0.001),
    (-2.345, -2.35), (0.0, 0.0), (5.0, 5.0)])
def test_paper_rounding(value, expected):
    assert paper_round(value) == expected


def test_rounding_applies_inside_lists():
    assert vl_literal([0.30000001192092896, 12.3456, 1.0]) == "[0.3, 12.3, 1.0]"
    assert vl_literal(3) == "3" and vl_literal("MIX") == "'MIX'" and vl_literal(True) == "True"


def test_estimate_is_in_the_range_of_a_code_tokenizer():
    counter = token_counter(None)
    assert counter.name == "estimate"
    text = entries()[0].path.read_text()
    n = counter.count(text)
    assert 0.15 * len(text) < n < 0.5 * len(text)
    assert counter.count("links.new(a.outputs[0], b.inputs[12])") >= 12
    assert EstimatedCounter().count("") == 0


def test_a_local_tokenizer_folder_is_used(tmp_path):
    tokenizers = pytest.importorskip("tokenizers")
    transformers = pytest.importorskip("transformers")
    tok = tokenizers.Tokenizer(tokenizers.models.WordLevel(
        {"[UNK]": 0, "nodes": 1, "new": 2}, unk_token="[UNK]"))
    tok.pre_tokenizer = tokenizers.pre_tokenizers.Whitespace()
    transformers.PreTrainedTokenizerFast(tokenizer_object=tok, unk_token="[UNK]") \
        .save_pretrained(tmp_path)
    counter = token_counter(str(tmp_path))
    assert counter.name.startswith("tokenizer:")
    assert counter.count("nodes new nodes") == 3

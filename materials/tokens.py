# SPDX-License-Identifier: GPL-3.0-or-later
"""Counting a program's tokens for the 2,048-token training budget.

With a local copy of the LLaMA 3 tokenizer (``MATFARM_TOKENIZER``: a folder that
``transformers.AutoTokenizer`` loads, e.g. the VLMaterial base model's) the count is exact.
Without one, :class:`EstimatedCounter` splits the text with the LLaMA 3 pre-tokenizer pattern
(letter runs with one leading symbol, digit groups of at most three, punctuation runs, line
breaks, spaces) and counts one token per piece, and ``ceil(n / 8)`` for letter runs longer than
eight characters; on code with short identifiers and numbers a 128k-entry BPE vocabulary
rarely splits a piece further. It is an estimate, reported under the name ``estimate``.
"""

from __future__ import annotations

import math
import re
from typing import Protocol

_PIECES = re.compile(
    r"'(?:[sdmt]|ll|ve|re)"                 # contractions
    r"|[^\r\n\w]?[^\W\d_]+"                  # a letter run, optionally after one symbol
    r"|\d{1,3}"                              # digits in groups of at most three
    r"| ?[^\s\w]+[\r\n]*"                    # punctuation (and '_') runs
    r"|_+"
    r"|\s*[\r\n]+"                           # line breaks with their indentation
    r"|\s+(?!\S)|\s+",
    re.IGNORECASE)


class TokenCounter(Protocol):
    """Counts tokens of a text."""

    name: str

    def count(self, text: str) -> int:
        """Number of tokens in ``text`` (no special tokens)."""
        ...


class EstimatedCounter:
    """The LLaMA 3 pre-tokenizer split, one token per piece (see the module docstring)."""

    name = "estimate"

    def count(self, text: str) -> int:
        """Estimated number of LLaMA 3 tokens."""
        n = 0
        for piece in _PIECES.findall(text):
            letters = piece.lstrip()
            n += math.ceil(len(letters) / 8) if len(letters) > 8 and letters.isalpha() else 1
        return n


class HFCounter:
    """A transformers tokenizer loaded from a local folder."""

    def __init__(self, path: str) -> None:
        from transformers import AutoTokenizer

        self._tok = AutoTokenizer.from_pretrained(path, local_files_only=True)
        self.name = f"tokenizer:{path}"

    def count(self, text: str) -> int:
        """Exact number of tokens."""
        return len(self._tok(text, add_special_tokens=False)["input_ids"])


def token_counter(path: str | None = None) -> TokenCounter:
    """The tokenizer at ``path`` when given, else the estimate."""
    return HFCounter(path) if path else EstimatedCounter()

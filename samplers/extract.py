# SPDX-License-Identifier: GPL-3.0-or-later
"""From a model's response to a candidate program, and the checks a sampler makes before rendering.

:func:`response_to_code` is the paper's extraction (REFERENCE.md 7.4): strip; when a fence
exists keep what follows the first one, drop a leading ``python``, cut at the next fence. The
result then goes through the sandbox's static policy (:func:`screen`), so a response with no
code, a syntax error or a forbidden construct is a typed rejection (``syntax`` or ``policy``)
that counts as an invalid sample without costing a render.
"""

from __future__ import annotations

from matfarm.materials.sandbox import PolicyViolation, ProgramSyntaxError, check_program
from matfarm.samplers.base import Candidate

FENCE = "```"


def response_to_code(response: str) -> str:
    """The program text in ``response`` (fenced or not, with or without a ``python`` tag)."""
    text = response.strip()
    if FENCE in text:
        text = text.split(FENCE, 1)[1]
        if text.startswith("python"):
            text = text[len("python"):]
        text = text.split(FENCE, 1)[0]
    return text


def screen(index: int, response: str, origin: str, finish: str | None = None) -> Candidate:
    """A candidate from a raw response: extracted, and rejected with a kind when it cannot run.

    ``finish`` is the backend's stop reason; ``length`` (the token budget ran out) is noted in
    the reason of a program that then fails to parse.
    """
    source = response_to_code(response)
    if not source.strip():
        return Candidate(index=index, source=source, origin=origin, rejected="no program in"
                         " the response", error_kind="syntax", response=response)
    try:
        check_program(source)
    except ProgramSyntaxError as err:
        why = f"{err}" + (" (the response hit the token limit)" if finish == "length" else "")
        return Candidate(index=index, source=source, origin=origin, rejected=why,
                         error_kind="syntax", response=response)
    except PolicyViolation as err:
        return Candidate(index=index, source=source, origin=origin, rejected=str(err),
                         error_kind="policy", response=response)
    return Candidate(index=index, source=source, origin=origin, response=response)

# SPDX-License-Identifier: GPL-3.0-or-later
"""A run folder's file names (jobs/outputs.py), past three digits too (N may be 10,000)."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from matfarm.jobs.outputs import (
    RunFolder,
    candidate_index,
    candidate_name,
    downloadable,
)
from matfarm.jobs.run import _write_candidates


def test_candidate_names_and_indices_round_trip_past_999():
    for index in (0, 7, 999, 1000, 1234, 9999):
        for ext in (".py", ".jpg", ".blend", "_response.txt"):
            name = candidate_name(index, ext)
            assert candidate_index(name) == index and candidate_index(f"x/{name}") == index
    assert candidate_name(7, ".jpg") == "cand_007.jpg"
    assert candidate_name(1234, ".jpg") == "cand_1234.jpg"
    for other in ("cand_12.jpg", "cand_007.png", "cand_007.jpg.tmp", "best.jpg", "cand_.py"):
        assert candidate_index(other) is None, other
    with pytest.raises(ValueError):
        candidate_name(1, ".exe")


def test_what_may_be_downloaded():
    for name in ("best.py", "result.json", "input.jpg", "candidates/cand_1234.jpg",
                 "candidates/cand_007_response.txt", "candidates/cand_1200.blend"):
        assert downloadable(name), name
    for name in ("candidates/cand_12.jpg", "candidates/../result.json", "cand_007.jpg",
                 "candidates/cand_007.jpg/x", "x/best.py", "best.py/", ".renders/x"):
        assert not downloadable(name), name


def test_surplus_candidates_go_also_past_999(tmp_path):
    """A job of n = 1,200 keeps cand_000..cand_1199 and drops what was rendered past it."""
    files = RunFolder(tmp_path)
    files.candidates.mkdir()
    for index in (7, 999, 1199, 1200, 1234):
        files.candidate(index, ".py").write_text("#\n")
        files.candidate(index, ".jpg").write_bytes(b"jpeg")
    _write_candidates(tmp_path, SimpleNamespace(n=1200, tried=[]))
    kept = sorted(candidate_index(p.name) for p in files.candidate_files())
    assert kept == [7, 7, 999, 999, 1199, 1199]
    assert files.downloads() == [f"candidates/{n}" for n in (
        "cand_007.jpg", "cand_007.py", "cand_999.jpg", "cand_999.py", "cand_1199.jpg",
        "cand_1199.py")]

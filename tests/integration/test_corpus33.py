# SPDX-License-Identifier: GPL-3.0-or-later
"""Every program of the Blender 3.3-style corpus runs on bpy 5.0 and is valid by default."""

from __future__ import annotations

import pytest

from tests.conftest import CORPUS_33, FULL, request

pytestmark = pytest.mark.blender
FILES = sorted(CORPUS_33.glob("*.py"))


def test_corpus_size():
    assert len(FILES) >= 30


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_corpus_program_is_valid(supervisor, path):
    res = supervisor.render(request(path.read_text(), FULL))
    assert res.valid, f"{res.error_kind}: {res.reason}"
    assert res.dialect == "3.3"

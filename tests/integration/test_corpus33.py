# SPDX-License-Identifier: GPL-3.0-or-later
"""Every program of the Blender 3.3-style corpus runs on bpy 5.0 and is valid.

Every program is judged at the test preset, whose threshold gives the default preset's
verdicts (all 37 corpus programs agree in ``bench/test_preset.py``'s run); a rotating sixth
(another each day, all of them over six days) is rendered at the default preset as well, the
paper's rule at 512x512.
"""

from __future__ import annotations

from datetime import date

import pytest

from tests.conftest import CORPUS_33, FULL, TEST, request

pytestmark = pytest.mark.blender

FILES = sorted(CORPUS_33.glob("*.py"))
ROTATION = 6
AT_DEFAULT = FILES[date.today().toordinal() % ROTATION::ROTATION]


def test_corpus_size():
    assert len(FILES) >= 30


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_corpus_program_is_valid(supervisor, path):
    res = supervisor.render(request(path.read_text(), TEST))
    assert res.valid, f"{res.error_kind}: {res.reason}"
    assert res.dialect == "3.3"


@pytest.mark.parametrize("path", AT_DEFAULT, ids=[p.stem for p in AT_DEFAULT])
def test_corpus_program_is_valid_at_the_default_preset(supervisor, path):
    res = supervisor.render(request(path.read_text(), FULL))
    assert res.valid, f"{res.error_kind}: {res.reason}"

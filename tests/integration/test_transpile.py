# SPDX-License-Identifier: GPL-3.0-or-later
"""program -> tree -> named program is a fixed point and renders the same pixels."""

from __future__ import annotations

import pytest

from matfarm.materials.library import entries
from matfarm.materials.transpile import literal, to_named
from matfarm.workers.settings import RenderSettings
from tests.conftest import CORPUS_33, request

pytestmark = pytest.mark.blender
EXAMPLES = CORPUS_33.parents[2] / "examples"
PROGRAMS = (sorted(CORPUS_33.glob("*.py")) + sorted(EXAMPLES.glob("*.py"))
            + [e.path for e in entries()])
SMALL = RenderSettings(samples=2, resolution=96)


def _graph(supervisor, source):
    res = supervisor.render(request(source, render=False, describe=True))
    assert res.error_kind is None, res.reason
    return res.graph


@pytest.mark.parametrize("path", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_named_round_trip_is_a_fixed_point(supervisor, path):
    first = to_named(_graph(supervisor, path.read_text()))
    second = to_named(_graph(supervisor, first))
    assert to_named(_graph(supervisor, second)) == second
    assert second.startswith("# matfarm: dialect=named blender=5.0")


@pytest.mark.parametrize("path", PROGRAMS[::3], ids=[p.stem for p in PROGRAMS[::3]])
def test_transpiled_program_renders_identically(supervisor, path):
    original = supervisor.render(request(path.read_text(), SMALL, describe=True))
    again = supervisor.render(request(to_named(original.graph), SMALL))
    assert again.jpeg == original.jpeg


def test_literals_round_trip_float32():
    import numpy as np

    for v in (0.31, 1.45, 0.20661157, 1e-5, 123456.7, 0.0, 2.0):
        f = float(np.float32(v))
        assert float(np.float32(float(literal(f)))) == f
    assert literal([1.0, 0.5]) == "[1.0, 0.5]" and literal("MIX") == "'MIX'"


def test_transpile_cli(tmp_path):
    from matfarm.cli import main

    out = tmp_path / "velvet.py"
    src = CORPUS_33 / "05_crushed_velvet.py"
    assert main(["transpile", str(src), "--out", str(out)]) == 0
    text = out.read_text()
    assert "ShaderNodeBsdfSheen" in text and "'ASHIKHMIN'" in text
    bad = tmp_path / "bad.py"
    bad.write_text("import os\n")
    assert main(["transpile", str(bad), "--out", str(tmp_path / "x.py")]) == 1

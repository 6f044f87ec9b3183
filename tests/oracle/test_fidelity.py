# SPDX-License-Identifier: GPL-3.0-or-later
"""3.3 programs look the same in matfarm (bpy 5.0.1) as in Blender 3.4.1 (Debian's, the oracle).

Both sides render the same studio with Cycles on the CPU; the full distribution over the corpus
is in BENCHMARKS.md (bench/fidelity_341.py). This test holds a subset that exercises the
converted node types to thresholds that a broken conversion fails.
"""

from __future__ import annotations

import pytest

from matfarm.workers.studio import RenderSettings
from tests.conftest import CORPUS_33, request
from tests.oracle.fidelity import compare, oracle_binary, render_oracle

pytestmark = [pytest.mark.blender, pytest.mark.oracle,
              pytest.mark.skipif(oracle_binary() is None,
                                 reason="Debian's Blender 3.4.1 (apt package 'blender') is absent")]

SETTINGS = RenderSettings(samples=16)
SUBSET = sorted(CORPUS_33.glob("*.py"))[::4]


@pytest.mark.parametrize("path", SUBSET, ids=[p.stem for p in SUBSET])
def test_matches_blender_341(supervisor, path, tmp_path):
    ours = supervisor.render(request(path.read_text(), SETTINGS))
    assert ours.valid, ours.reason
    oracle = render_oracle(path, tmp_path / "oracle.jpg", samples=SETTINGS.samples)
    diff = compare(oracle, ours.jpeg)
    assert diff["corr_8px"] > 0.95, diff
    assert diff["mae_8px"] < 0.05, diff

# SPDX-License-Identifier: GPL-3.0-or-later
"""Every 3.3 corpus program looks the same in matfarm (bpy 5.0.1) as in Blender 3.4.1.

Both sides render the same studio with Cycles on the CPU at :data:`SETTINGS`. Blender 3.4.1's
renders (Debian's, the oracle) are kept in ``references_341/`` (``tests/oracle/references.py``:
used only while the programs, the scene, the settings and the Blender build are the ones they
were made with; anything else is rendered by Blender 3.4.1 on the spot); the set must be
current, and a rotating sixth of the corpus is rendered again in Blender 3.4.1 every run and
must give the same pixels. A program passes when its
pattern correlates (``corr_8px``) above :data:`CORR_MIN` and its tone and colour differ
(``mae_8px``) below :data:`MAE_MAX`. The programs known to differ are listed with their
measured values, the thresholds they are held to and why, in
``known_render_differences.json``; a listed program that now meets the general thresholds
fails too, so that the list stays exact; a listed program is still held to its own bounds
on pattern, tone and mean colour (``mean_rgb_diff``). The full distribution at 512 px is in
BENCHMARKS.md (``bench/fidelity_341.py``).
"""

from __future__ import annotations

import json
from datetime import date
from pathlib import Path

import numpy as np
import pytest

from matfarm.workers.settings import RenderSettings
from tests.conftest import CORPUS_33, request
from tests.oracle import references
from tests.oracle.fidelity import compare, oracle_binary, pixels, render_oracle_many

pytestmark = [pytest.mark.blender, pytest.mark.oracle,
              pytest.mark.skipif(oracle_binary() is None,
                                 reason="Debian's Blender 3.4.x (apt package 'blender') is absent")]

SETTINGS = RenderSettings(samples=16, resolution=256)
CORR_MIN = 0.95
MAE_MAX = 0.05
PROGRAMS = sorted(CORPUS_33.glob("*.py"))
KNOWN = json.loads((Path(__file__).with_name("known_render_differences.json")).read_text())


ROTATION = 6
ROTATED = PROGRAMS[date.today().toordinal() % ROTATION::ROTATION]


@pytest.fixture(scope="module")
def oracle_renders(tmp_path_factory):
    """Blender 3.4.1's render of every corpus program (bytes, or the error as a string)."""
    got, _ = references.oracle_renders(PROGRAMS, tmp_path_factory.mktemp("oracle"))
    return got


def test_the_kept_references_are_what_they_were_made_with():
    assert (references.SAMPLES, references.RESOLUTION) == (SETTINGS.samples,
                                                          SETTINGS.resolution)
    found = references.problems(PROGRAMS)
    assert not found, (f"{len(found)} Blender 3.4.1 references are not current (make them"
                       f" again: .venv/bin/python -m tests.oracle.references): {found[:8]}")


def test_a_rotating_sixth_renders_in_blender_341_as_kept(tmp_path):
    kept = references.current(ROTATED)
    assert set(kept) == set(ROTATED), "not current (see the test above)"
    now = render_oracle_many([(p, tmp_path / f"{p.stem}.jpg") for p in ROTATED],
                             samples=SETTINGS.samples, resolution=SETTINGS.resolution,
                             timeout=600)
    # the pixels, not the bytes: Blender 3.4.1 writes each render's time into the JPEG
    differ = [p.stem for p in ROTATED
              if isinstance(now[p], str) or not np.array_equal(pixels(now[p]), pixels(kept[p]))]
    assert not differ, f"Blender 3.4.1 renders these differently now: {differ}"


def test_the_known_differences_name_corpus_programs():
    names = {p.stem for p in PROGRAMS}
    assert set(KNOWN["programs"]) <= names, set(KNOWN["programs"]) - names
    for name, entry in KNOWN["programs"].items():
        assert entry["reason"], name
        assert entry["corr_min"] < CORR_MIN or entry["mae_max"] > MAE_MAX, name


@pytest.mark.parametrize("path", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_matches_blender_341(supervisor, oracle_renders, path):
    oracle = oracle_renders[path]
    assert isinstance(oracle, bytes), f"Blender 3.4.1 could not render {path.name}: {oracle}"
    ours = supervisor.render(request(path.read_text(), SETTINGS))
    # The 12,000-byte validity rule is the paper's rule for 512x512 JPEGs; at 256 px a
    # textured render can fall under it, so "degenerate" is not a failure here: only
    # the picture is compared.
    assert ours.error_kind in (None, "degenerate") and ours.jpeg, ours.reason
    diff = compare(oracle, ours.jpeg)
    known = KNOWN["programs"].get(path.stem)
    if known is None:
        assert diff["corr_8px"] > CORR_MIN, diff
        assert diff["mae_8px"] < MAE_MAX, diff
        return
    assert diff["corr_8px"] > known["corr_min"], (known["reason"], diff)
    assert diff["mae_8px"] < known["mae_max"], (known["reason"], diff)
    assert diff["mean_rgb_diff"] < known["rgb_max"], (known["reason"], diff)
    assert not (diff["corr_8px"] > CORR_MIN and diff["mae_8px"] < MAE_MAX), (
        f"{path.stem} now matches Blender 3.4.1: take it out of known_render_differences.json",
        diff)

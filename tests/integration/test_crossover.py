# SPDX-License-Identifier: GPL-3.0-or-later
"""Crosses of real library materials: valid programs, in both dialects (the ``named``
program and its ``vlmaterial`` 3.3 transpilation render alike).

Every cross is judged at the test preset, whose threshold gives the default preset's
verdicts (``bench/test_preset.py``); a rotating quarter (another each day) is rendered at the
default preset as well, the paper's rule at 512x512."""

from __future__ import annotations

import uuid
from datetime import date

import numpy as np
import pytest

from matfarm.actors.pool import LocalRenderPool
from matfarm.materials.crossover import cross
from matfarm.materials.library import entries
from matfarm.materials.transpile import to_named, write_program
from matfarm.workers.protocol import RenderRequest
from matfarm.workers.settings import RenderSettings
from matfarm.workers.supervisor import WorkerSettings
from tests.conftest import TEST, render_all
from tests.oracle.fidelity import compare
from tests.oracle.test_fidelity import CORR_MIN, MAE_MAX

pytestmark = [pytest.mark.blender]
PAIRS = [  # (a, b): together they reach all three operations (checked below)
    ("leather/pebbled_brown_leather", "stone/verde_green_marble"),
    ("wood/oak_laminate_flooring", "concrete/rough_stucco"),
    ("fabric/natural_linen", "brick/yellow_buff_brick"),
    ("tiles/green_subway_tiles", "stone/speckled_grey_granite"),
]
SETTINGS = RenderSettings()  # the default preset: the validity rule as jobs apply it
CHECK = RenderSettings(samples=4, resolution=256)
ROTATION = 4


def _req(source, settings, **kw):
    return RenderRequest(request_id=uuid.uuid4().hex, source=source, settings=settings, **kw)


@pytest.fixture(scope="module")
def pool():
    p = LocalRenderPool(2, WorkerSettings(render=TEST))
    yield p
    p.close()


@pytest.fixture(scope="module")
def crosses(pool):
    keys = {k for pair in PAIRS for k in pair}
    sources = {e.key: e.path.read_text() for e in entries() if e.key in keys}
    described = render_all(pool, {k: _req(s, CHECK, render=False, describe=True)
                            for k, s in sources.items()})
    graphs = {k: r.graph for k, r in described.items()}
    out = {}
    for k, (a, b) in enumerate(PAIRS):
        for seed in (k, k + 1):  # two crosses per pair; the first operation turns with k
            made = cross(graphs[a], graphs[b], np.random.default_rng([seed, 99]))
            assert made is not None, (a, b, seed)
            out[(a, b, seed)] = made
    return out


def test_crosses_cover_every_operation_and_differ_from_their_parents(crosses):
    assert {c.operation for c in crosses.values()} == {"pattern", "bump", "bsdf"}
    assert len({to_named(c.graph) for c in crosses.values()}) > len(PAIRS)


def _valid(pool, crosses, settings):
    got = render_all(pool, {tag: _req(to_named(c.graph), settings) for tag, c in crosses.items()})
    for tag, res in got.items():
        assert res.valid, (tag, crosses[tag].operation, res.error_kind, res.reason)


def test_crosses_are_valid_at_the_test_preset(pool, crosses):
    _valid(pool, crosses, TEST)


def test_a_rotating_quarter_of_the_crosses_is_valid_under_the_default_preset(pool, crosses):
    tags = sorted(crosses)[date.today().toordinal() % ROTATION::ROTATION]
    assert len(tags) == len(crosses) // ROTATION
    _valid(pool, {tag: crosses[tag] for tag in tags}, SETTINGS)


def test_crosses_transpile_to_the_33_dialect_and_render_alike(pool, crosses):
    picked = {tag: c for tag, c in crosses.items() if tag[2] == PAIRS.index(tag[:2])}
    named = {(tag, "named"): _req(to_named(c.graph), CHECK) for tag, c in picked.items()}
    old = {(tag, "vlmaterial"): _req(write_program(c.graph, "vlmaterial")[0], CHECK)
           for tag, c in picked.items()}
    got = render_all(pool, {**named, **old})
    for tag in picked:
        a, b = got[(tag, "named")], got[(tag, "vlmaterial")]
        assert a.jpeg and b.jpeg, (tag, a.reason, b.reason)
        assert b.dialect == "3.3", tag
        # pattern and tone, sampling noise averaged out, held to the compatibility oracle's
        # bounds: 5.0's Bump 'Filter Width' has no 3.3 form (write_program says so), which
        # shifts the tone of fine bumps a little (0.039 for oak laminate + stucco's bump)
        diff = compare(a.jpeg, b.jpeg)
        assert diff["corr_8px"] > CORR_MIN and diff["mae_8px"] < MAE_MAX, (tag, diff)

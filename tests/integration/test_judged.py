# SPDX-License-Identifier: GPL-3.0-or-later
"""Agreement of the weights-free metrics with a person's judgement (tests/data/judged).

The judged library materials are rendered once per module at the ranking preset the pipeline
uses (materials added to the library after the judgement are not judged, so not rendered).
Floors sit below the values measured in BENCHMARKS.md ("Metric agreement"), so a change that
makes a metric agree less fails.
"""

from __future__ import annotations

import asyncio
import io
from pathlib import Path

import pytest
from PIL import Image

from matfarm.actors.pool import LocalRenderPool
from matfarm.jobs import library_index
from matfarm.jobs.library_index import RANKING_SETTINGS
from matfarm.materials.library import entries
from matfarm.scoring import Scorer, ScoringConfig, get_metric
from matfarm.scoring.agreement import agreement, distance_table, load_judged
from matfarm.scoring.images import load_image, pil_to_tensor
from matfarm.workers.supervisor import WorkerSettings

pytestmark = pytest.mark.blender
ROOT = Path(__file__).resolve().parents[2]
JUDGED = load_judged(ROOT / "tests" / "data" / "judged" / "photos.json")
PHOTOS = ROOT.parent / "shared" / "photos"


@pytest.fixture(scope="module")
def photos():
    files = [PHOTOS / f"{p.photo}.png" for p in JUDGED.photos]
    missing = [f.name for f in files if not f.exists()]
    if missing:
        pytest.fail(f"judged photos missing from {PHOTOS}: {missing}")
    return {p.photo: load_image(f) for p, f in zip(JUDGED.photos, files, strict=True)}


@pytest.fixture(scope="module")
def library_jpegs(library_cache):
    """``{stem: JPEG bytes}`` of the judged library materials at the ranking preset, as the
    library sampler renders them (the session's library cache)."""
    by_stem = {e.path.stem: e for e in entries()}
    missing = [m for m in JUDGED.materials if m not in by_stem]
    assert not missing, f"judged materials no longer in the library: {missing}"
    pool = LocalRenderPool(2, WorkerSettings(render=RANKING_SETTINGS))
    try:
        items = asyncio.run(library_index.library_renders(pool, library_cache))
    finally:
        pool.close()
    stems = {by_stem[stem].key: stem for stem in JUDGED.materials}
    return {stems[key]: jpeg for key, _, _, jpeg in items if key in stems}


@pytest.fixture(scope="module")
def library_renders(library_jpegs):
    """``{stem: image}`` of the same renders."""
    out = {}
    for stem, jpeg in library_jpegs.items():
        with Image.open(io.BytesIO(jpeg)) as img:
            out[stem] = pil_to_tensor(img)
    return out


def _table(name, photos, library_renders):
    cfg = ScoringConfig(size=256)
    return distance_table(get_metric(name, cfg), photos, library_renders, cfg.size)


@pytest.fixture(scope="module")
def appearance_table(photos, library_jpegs, library_cache):
    """appearance's distances, photos x the 179 judged materials, computed as the library
    ranking of a job computes them: the default configuration, the JPEGs' descriptors kept
    in the session's store (a job earlier in the session described them; alone, this does)."""
    store = library_cache / "descriptors"
    stems = list(library_jpegs)
    jpegs = [library_jpegs[s] for s in stems]
    table = {}
    for photo, image in photos.items():
        scorer = Scorer("appearance", image)
        values = scorer.score_encoded(jpegs, scorer.store(store)).values
        table[photo] = dict(zip(stems, values, strict=True))
    return table


def test_appearance_agrees_with_the_judged_set(appearance_table):
    agr = agreement(JUDGED, appearance_table, "appearance")
    # measured over all 179 materials (BENCHMARKS.md, at the default 512 px, as here):
    # top-1 25 %, top-3 50 %, 72/82 triplets (at 256 px top-1 falls to 2 of 12)
    assert len(agr.judged) == 12
    assert agr.top(3) >= 0.4, [(r.photo, r.top) for r in agr.photos]
    assert agr.top(1) >= 0.15, [(r.photo, r.top) for r in agr.photos]
    assert agr.triplet_accuracy >= 0.83, f"{agr.triplets_right}/{agr.triplets_total}"


def test_appearance_agrees_better_than_texture_swd(appearance_table, photos, library_renders):
    # texture-swd at 256 px (it is not stored, and the comparison holds there too)
    new = agreement(JUDGED, appearance_table, "appearance")
    old = agreement(JUDGED, _table("texture-swd", photos, library_renders), "texture-swd")
    assert new.triplets_right > old.triplets_right + 15  # measured 72 against 47
    assert new.top(3) > old.top(3)

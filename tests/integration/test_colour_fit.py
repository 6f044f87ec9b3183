# SPDX-License-Identifier: GPL-3.0-or-later
"""Colour fitting with real renders: materials of every colour-graph shape in the library
(ramp stops; a Mix colour and ramp stops; Brick Texture colours; Mix colours alone; Checker
colours) and a flat Principled colour arrive near the target's mean CIELAB colour."""

from __future__ import annotations

import asyncio
import io
import uuid

import numpy as np
import pytest
from PIL import Image

from matfarm.actors.pool import LocalRenderPool
from matfarm.jobs.colour_fit import FIT_SETTINGS, colour_stats, fit_colours, lab_distance
from matfarm.materials.library import entries
from matfarm.materials.recolour import colour_params
from matfarm.workers.protocol import RenderRequest
from matfarm.workers.supervisor import WorkerSettings
from tests.builders import flat_principled_program
from tests.conftest import render_all

pytestmark = [pytest.mark.blender]
SHAPES = {  # library key -> the target colour (sRGB) it is fitted to
    "leather/smooth_tan_leather": (0.4, 0.5, 0.75),  # a blue leather
    "brick/old_red_brick": (0.55, 0.55, 0.5),  # a grey brick
    "brick/red_brick_running_bond": (0.75, 0.65, 0.4),  # a buff brick
    "fabric/breton_stripe_jersey": (0.3, 0.45, 0.25),  # a green stripe
    "pattern/red_cream_checkerboard": (0.4, 0.4, 0.45),  # a grey checker
}
MAX_AFTER = 6.0
"""Mean CIELAB distance the fit must reach (about two just-noticeable differences).

Targets are within what the materials can show: the light's reflection on a glossy material
puts a floor under how dark its render can get (about L* 31-36 for these two at colour 0),
which no colour can lower."""


def _photo(rgb: tuple[float, float, float]) -> bytes:
    """A 'photo': a blotchy texture about ``rgb`` (sRGB), 256 px JPEG."""
    rng = np.random.default_rng(1)
    blotch = np.asarray(Image.fromarray((rng.random((16, 16)) * 255).astype("uint8"))
                        .resize((256, 256), Image.Resampling.BICUBIC)) / 255.0 - 0.5
    pix = np.clip(np.array(rgb) * (1 + 0.4 * blotch[..., None]), 0, 1)
    buf = io.BytesIO()
    Image.fromarray((pix * 255 + 0.5).astype("uint8")).save(buf, "JPEG", quality=92)
    return buf.getvalue()


@pytest.fixture(scope="module")
def pool():
    p = LocalRenderPool(2, WorkerSettings(render=FIT_SETTINGS))
    yield p
    p.close()


@pytest.fixture(scope="module")
def graphs(pool):
    """key -> described graph of each material under test (and the flat Principled)."""
    sources = {e.key: e.path.read_text() for e in entries() if e.key in SHAPES}
    sources["flat"] = flat_principled_program((0.6, 0.1, 0.1, 1.0), 0.5)

    described = render_all(pool, {key: RenderRequest(
        request_id=uuid.uuid4().hex, source=src, settings=FIT_SETTINGS, render=False,
        describe=True) for key, src in sources.items()})
    for key, res in described.items():
        assert res.graph is not None, (key, res.reason)
    return {key: res.graph for key, res in described.items()}


def test_every_shape_has_colour_parameters(graphs):
    assert set(graphs) == {*SHAPES, "flat"}
    kinds = {key: {p.kind for p in colour_params(g)} for key, g in graphs.items()}
    assert kinds["leather/smooth_tan_leather"] == {"stop_color"}
    assert kinds["fabric/breton_stripe_jersey"] == {"input"}
    assert kinds["brick/red_brick_running_bond"] == {"input", "stop_color"}
    assert [p.id for p in colour_params(graphs["flat"])] == ["Principled BSDF:inputs/Base Color"]


def test_fits_reach_the_target_colour(pool, graphs):
    results = {}
    for key, rgb in [*SHAPES.items(), ("flat", (0.35, 0.55, 0.4))]:
        photo = _photo(rgb)
        [fit] = asyncio.run(fit_colours([(key, graphs[key])], photo, pool))
        results[key] = fit.record
        assert fit.record.renders == 5
        # the fitted material, rendered afresh, is where the fit said it is
        pool.submit("check", RenderRequest(request_id=uuid.uuid4().hex,
                                           source=_named(fit.graph), settings=FIT_SETTINGS))
        _, res = asyncio.run(pool.next())
        again = lab_distance(colour_stats(res.jpeg), colour_stats(photo))
        assert again == pytest.approx(fit.record.lab_distance_after, abs=1e-6)
    for key, rec in results.items():
        assert rec.lab_distance_after < MAX_AFTER, (key, rec)
        assert rec.lab_distance_after < rec.lab_distance_before / 3, (key, rec)


def test_fitting_is_deterministic_and_batches_like_one_at_a_time(pool, graphs):
    keys = ["leather/smooth_tan_leather", "fabric/breton_stripe_jersey"]
    photo = _photo((0.5, 0.3, 0.2))
    together = asyncio.run(fit_colours([(k, graphs[k]) for k in keys], photo, pool))
    alone = [asyncio.run(fit_colours([(k, graphs[k])], photo, pool))[0] for k in keys]
    assert [f.graph for f in together] == [f.graph for f in alone]
    assert [f.record for f in together] == [f.record for f in alone]


def _named(graph):
    from matfarm.materials.transpile import to_named

    return to_named(graph)

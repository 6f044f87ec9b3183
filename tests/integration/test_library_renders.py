# SPDX-License-Identifier: GPL-3.0-or-later
"""The library's renders at the ranking preset, as shipped (``materials/data/library_renders``):
current for every material, the same pictures Blender renders now (a rotating sample), and
used by the library index in place of rendering, which renders only what they lack."""

from __future__ import annotations

import asyncio
import io
from datetime import date

import msgspec
import numpy as np
import pytest
from PIL import Image

from matfarm.actors.pool import LocalRenderPool
from matfarm.jobs import library_index
from matfarm.jobs.library_index import RANKING_SETTINGS, SHIPPED_DIR, cache_key, library_renders
from matfarm.materials.data import render_library
from matfarm.materials.graph import MaterialGraph
from matfarm.materials.library import entries
from matfarm.workers.supervisor import WorkerSettings
from tests.conftest import request

pytestmark = pytest.mark.blender
ENTRIES = entries()
ROTATION = 30
"""Every shipped render is compared with a fresh one once per this many days."""
SAMPLE = ENTRIES[date.today().toordinal() % ROTATION::ROTATION]


def _pixels(jpeg: bytes) -> np.ndarray:
    with Image.open(io.BytesIO(jpeg)) as img:
        return np.asarray(img.convert("RGB"), dtype=np.float64) / 255.0


def test_the_shipped_renders_are_current():
    found = render_library.problems(SHIPPED_DIR)
    assert not found, ("the shipped library renders are not current (render them again "
                       "with `.venv/bin/python materials/data/render_library.py`):\n"
                       + "\n".join(found[:20]))
    assert library_index.shipped_keys(SHIPPED_DIR) == frozenset(render_library.expected()
                                                                .values())


@pytest.mark.parametrize("entry", SAMPLE, ids=[e.key for e in SAMPLE])
def test_a_shipped_render_is_what_blender_renders_now(supervisor, entry):
    """Rendered again at the ranking preset: the same graph, and the same picture (byte for
    byte here; a mean difference under 0.5 % allows another CPU's floating point)."""
    h = cache_key(entry.source, RANKING_SETTINGS)
    res = supervisor.render(request(entry.source, RANKING_SETTINGS, describe=True))
    assert res.jpeg and res.graph is not None, f"{entry.key}: {res.error_kind}: {res.reason}"
    shipped = (SHIPPED_DIR / f"{h}.jpg").read_bytes()
    diff = np.abs(_pixels(res.jpeg) - _pixels(shipped)).mean()
    assert diff < 0.005, (entry.key, diff)
    graph = msgspec.json.decode((SHIPPED_DIR / f"{h}.graph.json").read_bytes(),
                                type=MaterialGraph)
    assert graph == res.graph, entry.key


def test_the_cache_key_follows_the_studio_scene(monkeypatch):
    """A cache made before a change to the studio's code is not read after it."""
    source = ENTRIES[0].source
    before = cache_key(source, RANKING_SETTINGS)
    assert before == cache_key(source, RANKING_SETTINGS.replace(threads=3))
    monkeypatch.setattr(library_index, "_studio_sha256", lambda: "another studio")
    assert cache_key(source, RANKING_SETTINGS) != before


class CountingPool:
    """A real render pool that counts what it is asked to render."""

    def __init__(self, pool):
        self.pool, self.submitted = pool, []

    def submit(self, tag, req):
        self.submitted.append(tag)
        self.pool.submit(tag, req)

    async def next(self):
        return await self.pool.next()


def test_the_index_takes_the_shipped_renders_and_renders_only_what_they_lack(tmp_path):
    pool = CountingPool(LocalRenderPool(1, WorkerSettings(render=RANKING_SETTINGS)))
    try:
        # a cache entry that differs under the same key (made with another bpy, or edited)
        # gives way to the shipped one
        h0 = cache_key(ENTRIES[0].source, RANKING_SETTINGS)
        (tmp_path / "fresh" / "library").mkdir(parents=True)
        (tmp_path / "fresh" / "library" / f"{h0}.jpg").write_bytes(b"stale")
        (tmp_path / "fresh" / "library" / f"{h0}.graph.json").write_bytes(
            (SHIPPED_DIR / f"{h0}.graph.json").read_bytes())
        shipped = asyncio.run(library_renders(pool, tmp_path / "fresh"))
        assert pool.submitted == [] and len(shipped) == len(ENTRIES)
        assert shipped[0][3] == (SHIPPED_DIR / f"{h0}.jpg").read_bytes()
        # without the shipped set, a cache that lacks two materials renders exactly those
        lacking = [ENTRIES[3].key, ENTRIES[-2].key]
        cache = tmp_path / "partial" / "library"
        cache.mkdir(parents=True)
        for key, source, _, _ in shipped:
            if key not in lacking:
                h = cache_key(source, RANKING_SETTINGS)
                for ext in (".jpg", ".graph.json"):
                    (cache / f"{h}{ext}").write_bytes((SHIPPED_DIR / f"{h}{ext}").read_bytes())
        again = asyncio.run(library_renders(pool, tmp_path / "partial", shipped=None))
        assert sorted(tag[1] for tag in pool.submitted) == sorted(lacking)
    finally:
        pool.pool.close()
    assert [k for k, *_ in again] == [k for k, *_ in shipped]
    for (key, _, graph, jpeg), (_, _, graph0, jpeg0) in zip(again, shipped, strict=True):
        if key in lacking:
            assert graph == graph0 and np.abs(_pixels(jpeg) - _pixels(jpeg0)).mean() < 0.005
    # a set made with another studio scene is not used
    other = tmp_path / "other"
    other.mkdir()
    (other / "manifest.json").write_text('{"studio_sha256": "0", "renders": {"a": "b"}}')
    assert library_index.shipped_keys(other) == frozenset()

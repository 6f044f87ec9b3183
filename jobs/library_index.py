# SPDX-License-Identifier: GPL-3.0-or-later
"""The library sampler's index: every shipped material rendered, described and ranked.

Renders and graphs are cached on disk by content hash (program text, render settings and
matfarm's graph/transpiler versions), so a machine renders the library once per preset.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import uuid
from pathlib import Path

import msgspec

from matfarm.actors.pool import RenderPool
from matfarm.errors import WorkerError
from matfarm.materials.graph import GRAPH_SCHEMA_VERSION, MaterialGraph
from matfarm.materials.library import entries
from matfarm.materials.transpile import TRANSPILER_VERSION
from matfarm.samplers.library import IndexEntry, LibraryIndex
from matfarm.workers.protocol import RenderRequest
from matfarm.workers.studio import RenderSettings

log = logging.getLogger(__name__)
RANKING_SETTINGS = RenderSettings(samples=4, resolution=256)
"""Library renders for ranking: cheap (the metric resizes to 512 anyway)."""


def _key(source: str, settings: RenderSettings) -> str:
    # threads left out: a Cycles render is the same at any thread count (test_worker.py)
    blob = json.dumps([source, settings.replace(threads=0).to_dict(), GRAPH_SCHEMA_VERSION,
                       TRANSPILER_VERSION],
                      sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:32]


def _write_whole(path: Path, data: bytes) -> None:
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex}.tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


async def library_renders(pool: RenderPool, cache_dir: Path, threads: int = 0,
                          settings: RenderSettings = RANKING_SETTINGS,
                          ) -> list[tuple[str, str, MaterialGraph, bytes]]:
    """(key, source, graph, jpeg) of every library material, rendering what is not cached
    with ``threads`` render threads (the pool's, so its workers keep their task pools)."""
    settings = settings.replace(threads=threads)
    cache = cache_dir / "library"
    cache.mkdir(parents=True, exist_ok=True)
    out: dict[str, tuple[str, str, MaterialGraph, bytes]] = {}
    todo = {}
    for entry in entries():
        source = entry.path.read_text(encoding="utf-8")
        h = _key(source, settings)
        jpg, graph = cache / f"{h}.jpg", cache / f"{h}.graph.json"
        if jpg.exists() and graph.exists():
            out[entry.key] = (entry.key, source, msgspec.json.decode(
                graph.read_bytes(), type=MaterialGraph), jpg.read_bytes())
            continue
        todo[entry.key] = (source, h)
        pool.submit(("library", entry.key), RenderRequest(
            request_id=uuid.uuid4().hex, source=source, name=entry.key, settings=settings,
            describe=True))
    for _ in range(len(todo)):
        (_, key), res = await pool.next()
        source, h = todo[key]
        if res.graph is None or not res.jpeg:
            raise WorkerError(f"library material {key} failed to render: {res.error_kind}:"
                              f" {res.reason}")
        # graph first, each file whole (written aside, then renamed): jobs that run at once
        # share the cache, and a reader takes an entry once both files exist
        _write_whole(cache / f"{h}.graph.json", msgspec.json.encode(res.graph))
        _write_whole(cache / f"{h}.jpg", res.jpeg)
        out[key] = (key, source, res.graph, res.jpeg)
    if todo:
        log.info("rendered %d library materials into %s", len(todo), cache)
    return [out[e.key] for e in entries()]


async def build_index(pool: RenderPool, scorer: object, cache_dir: Path,
                      threads: int = 0) -> LibraryIndex:
    """Rank the library against the scorer's target (ties broken by library order)."""
    items = await library_renders(pool, cache_dir, threads)
    # the renders' descriptors are kept beside them: each is described once per machine
    losses = await scorer.losses([jpeg for _, _, _, jpeg in items],
                                 store=str(cache_dir / "descriptors"))
    ranked = sorted(zip(items, losses, strict=True), key=lambda x: x[1])
    return LibraryIndex(metric=scorer.name, entries=tuple(
        IndexEntry(key=key, source=source, graph=graph, loss=float(loss))
        for (key, source, graph, _), loss in ranked))

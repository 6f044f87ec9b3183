# SPDX-License-Identifier: GPL-3.0-or-later
"""The library sampler's index: every shipped material rendered, described and ranked.

Renders and graphs are cached on disk by content hash (program text, render settings and
matfarm's graph/transpiler versions), so a machine renders the library once per preset. The
renders at the ranking preset ship with matfarm (``materials/data/library_renders``, made by
``materials/data/render_library.py``): a fresh machine renders only what they lack, which is
nothing while they are current (the same studio scene, bpy and library).
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import uuid
from functools import cache
from importlib import metadata
from pathlib import Path

import msgspec

from matfarm import materials
from matfarm.actors.pool import RenderPool
from matfarm.errors import WorkerError
from matfarm.materials.graph import GRAPH_SCHEMA_VERSION, MaterialGraph
from matfarm.materials.library import entries
from matfarm.materials.transpile import TRANSPILER_VERSION
from matfarm.samplers.library import IndexEntry, LibraryIndex
from matfarm.workers import studio
from matfarm.workers.protocol import RenderRequest
from matfarm.workers.settings import RenderSettings

log = logging.getLogger(__name__)
RANKING_SETTINGS = RenderSettings(samples=4, resolution=256)
"""Library renders for ranking: cheap (the metric resizes to 512 anyway)."""
SHIPPED_DIR = Path(materials.__file__).parent / "data" / "library_renders"
"""The library's renders at the ranking preset, as shipped: ``<key>.jpg``, ``<key>.graph.json``
and ``manifest.json`` (what they were made with)."""


def studio_depends() -> dict[str, str]:
    """What a library render depends on beyond its cache key: the studio scene (the SHA-256
    of ``workers/studio.py``) and bpy's version ("" in a process without bpy: its workers
    have it). The shipped set and the validity records are current only while these are."""
    try:
        bpy = metadata.version("bpy")
    except metadata.PackageNotFoundError:
        bpy = ""
    return {"studio_sha256": _studio_sha256(), "bpy": bpy}


@cache
def _studio_sha256() -> str:
    return hashlib.sha256(Path(studio.__file__).read_bytes()).hexdigest()


def read_manifest(folder: Path) -> dict | None:
    """The shipped set's ``manifest.json`` in ``folder``; None when missing or unreadable."""
    try:
        return json.loads((folder / "manifest.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def manifest_mismatch(manifest: dict) -> list[str]:
    """How the studio scene or bpy a set was made with differs from today's (bpy is not
    compared where this process cannot tell its version)."""
    return [f"made with {k} {manifest.get(k)!r}, now {v!r}"
            for k, v in studio_depends().items() if v and manifest.get(k) != v]


@cache
def shipped_keys(folder: Path = SHIPPED_DIR) -> frozenset[str]:
    """Keys of the renders in ``folder`` that can stand for a render now; empty when the
    folder or its manifest is missing or was made with another studio scene or bpy."""
    manifest = read_manifest(folder)
    if manifest is None:
        return frozenset()
    if manifest_mismatch(manifest):
        log.info("the shipped library renders are unused: %s", "; ".join(
            manifest_mismatch(manifest)))
        return frozenset()
    return frozenset(manifest.get("renders", {}).values())


def _read(folder: Path, h: str) -> tuple[MaterialGraph, bytes] | None:
    jpg, graph = folder / f"{h}.jpg", folder / f"{h}.graph.json"
    if not (jpg.exists() and graph.exists()):
        return None
    return msgspec.json.decode(graph.read_bytes(), type=MaterialGraph), jpg.read_bytes()


def cache_key(source: str, settings: RenderSettings) -> str:
    """A library render's cache key: its program and settings (threads aside), the studio
    scene's code, matfarm's graph schema and transpiler versions (a cache made before a
    change to the studio is not read after it)."""
    # threads left out: a Cycles render is the same at any thread count (test_worker.py)
    blob = json.dumps([source, settings.replace(threads=0).to_dict(), _studio_sha256(),
                       GRAPH_SCHEMA_VERSION, TRANSPILER_VERSION],
                      sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:32]


def _write_whole(path: Path, data: bytes) -> None:
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex}.tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


async def library_renders(pool: RenderPool, cache_dir: Path, threads: int = 0,
                          settings: RenderSettings = RANKING_SETTINGS,
                          shipped: Path | None = SHIPPED_DIR,
                          ) -> list[tuple[str, str, MaterialGraph, bytes]]:
    """(key, source, graph, jpeg) of every library material, from the ``shipped`` renders
    (None: never) while they are current, else from the cache, else rendered into the
    cache with ``threads`` render threads (the pool's, so its workers keep their task
    pools)."""
    settings = settings.replace(threads=threads)
    cache = cache_dir / "library"
    cache.mkdir(parents=True, exist_ok=True)
    ready = shipped_keys(shipped) if shipped is not None else frozenset()
    out: dict[str, tuple[str, str, MaterialGraph, bytes]] = {}
    todo = {}
    for entry in entries():
        source = entry.path.read_text(encoding="utf-8")
        h = cache_key(source, settings)
        # a current shipped render first: a cache made before a studio change may be stale
        found = (_read(shipped, h) if h in ready else None) or _read(cache, h)
        if found is not None:
            out[entry.key] = (entry.key, source, *found)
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

# SPDX-License-Identifier: GPL-3.0-or-later
"""Bulk material generation into a Blender asset library (``matfarm library build``).

Inputs are images (each runs the whole pipeline, :func:`matfarm.jobs.run.run_job`, and its best
material is kept) and material programs (each is rendered as it is, plus ``variants``
parameter-augmented versions, VLMaterial's AUG mode, kept when valid). Every material becomes
its own ``.blend`` file, the material marked as an asset with our render as its preview, name,
provenance description, tags, author/license and catalog. The library folder::

    LIBRARY_DIR/
      blender_assets.cats.txt      catalogs (Blender's format; UUIDs kept across rebuilds)
      <catalog path>/<Asset_Name>.blend
      previews/<asset id>.jpg      256x256 previews (the contact sheet's thumbnails)
      index.json                   every asset with its provenance, and the failures
      contact.html                 a contact sheet
      .matfarm/                    batch.json, the ledger state.jsonl, runs/<item id>/

The build is a batch (:mod:`matfarm.jobs.batch`): items run concurrently on one shared render
pool, each finished item is recorded in the ledger, a failing item (unreadable image, broken
program, no valid candidate) is recorded and the others go on, and a build started again on the
same folder redoes no finished item. Asset names, files and catalog ids depend only on the
inputs and the ledger, so a resumed build gives the library an uninterrupted one gives.
"""

from __future__ import annotations

import hashlib
import html
import io
import logging
import os
import re
import urllib.parse
import uuid
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import msgspec

from matfarm import __version__
from matfarm.errors import InputError, MatfarmError
from matfarm.jobs.batch import (
    IMAGE_SUFFIXES,
    PROGRAM_SUFFIXES,
    FarmShare,
    Item,
    Ledger,
    check_batch_folder,
    collect,
    outcome_fields,
    run_items,
    safe_part,
    write_json,
)
from matfarm.jobs.budget import exhausted as budget_spent
from matfarm.jobs.events import Progress, quiet
from matfarm.jobs.farm import Farm
from matfarm.jobs.library_index import library_renders
from matfarm.jobs.models import JobSpec
from matfarm.jobs.run import run_pipeline
from matfarm.workers.protocol import AssetInfo, RenderRequest, RenderResult
from matfarm.workers.settings import RenderSettings

log = logging.getLogger(__name__)
LIBRARY_SCHEMA_VERSION = 1
CATS_FILE = "blender_assets.cats.txt"
META = ".matfarm"
DEFAULT_CATALOG = "Unsorted"
"""Catalog of items that sit directly in an input folder (``--catalogs folders``)."""
PREVIEW_SIZE = 256
CATALOG_NAMESPACE = uuid.uuid5(uuid.NAMESPACE_URL, "matfarm:asset-catalog")
CATS_HEADER = """# This is an Asset Catalog Definition file for Blender.
#
# Empty lines and lines starting with `#` will be ignored.
# The first non-ignored line should be the version indicator.
# Other lines are of the format "UUID:catalog/path/for/assets:simple catalog name"
# Written by matfarm {version}; Blender keeps these UUIDs when it rewrites the file.

VERSION 1

"""
CatalogMode = Literal["folders", "tags"]


class LibrarySpec(msgspec.Struct, frozen=True, kw_only=True):
    """Everything that decides a library build's materials (recorded in ``batch.json``)."""

    schema_version: int = LIBRARY_SCHEMA_VERSION
    job: JobSpec = msgspec.field(default_factory=JobSpec)
    """Pipeline settings for image inputs (n, k, mcmc_iters, sampler, seed...)."""
    variants: int = 0
    """Program inputs: parameter-augmented variants per program (kept when valid)."""
    catalogs: CatalogMode = "folders"
    """``folders``: the input folder structure; ``tags``: each asset's first tag."""
    tags: list[str] = []
    """Extra tags on every asset."""
    author: str = ""
    license: str = ""
    copyright: str = ""

    def check(self) -> LibrarySpec:
        """Raise InputError for values out of bounds; returns self."""
        self.job.check()
        if not 0 <= self.variants <= 100:
            raise InputError("variants must be 0..100")
        if self.catalogs not in ("folders", "tags"):
            raise InputError("catalogs must be 'folders' or 'tags'")
        for tag in self.tags:
            if not tag.strip() or len(tag) > 63:
                raise InputError(f"tag {tag!r}: tags must be 1..63 characters, not blank")
        for name in ("author", "license", "copyright"):
            if any(c in getattr(self, name) for c in "\r\n"):
                raise InputError(f"{name} must be one line")
        return self


@dataclass(frozen=True)
class Planned:
    """One item with the names its assets get."""

    item: Item
    kind: Literal["image", "program"]
    name: str
    """Asset name of the item's material (variants add `` vNN``)."""
    catalog: str
    """Catalog path (``/`` between parts)."""
    catalog_id: str
    tags: tuple[str, ...]
    source: str
    """The input as shown in descriptions (relative)."""


# -- names, catalogs ---------------------------------------------------------------------------

def readable(stem: str) -> str:
    """A file stem as an asset name: ``red_brick`` -> ``Red Brick``."""
    words = [w for w in re.split(r"[\s_\-.]+", stem) if w]
    return " ".join(w[:1].upper() + w[1:] for w in words) or "Material"


def file_stem(name: str) -> str:
    """An asset name as a file stem: ``Red Brick v01`` -> ``Red_Brick_v01``."""
    return safe_part(name.replace(" ", "_"))


def stable_hash(text: str) -> int:
    """A 32-bit hash of ``text`` that is the same in every process (unlike ``hash``)."""
    return int.from_bytes(hashlib.sha256(text.encode("utf-8")).digest()[:4], "big")


def catalog_uuid(path: str) -> str:
    """The catalog UUID matfarm gives ``path`` when no catalog file names it yet."""
    return str(uuid.uuid5(CATALOG_NAMESPACE, path))


def parents(path: str) -> list[str]:
    """``a/b/c`` -> ``["a", "a/b", "a/b/c"]``."""
    parts = path.split("/")
    return ["/".join(parts[:i]) for i in range(1, len(parts) + 1)]


def read_cats(path: Path) -> list[tuple[str, str, str]]:
    """(uuid, catalog path, simple name) of each catalog in a cats file (none if absent)."""
    if not path.exists():
        return []
    out = []
    for line in path.read_text(encoding="utf-8").splitlines():
        line = line.strip()
        if not line or line.startswith("#") or line.startswith("VERSION"):
            continue
        parts = line.split(":", 2)
        if len(parts) >= 2:
            out.append((parts[0], parts[1], parts[2] if len(parts) > 2 else ""))
    return out


def write_cats(path: Path, existing: list[tuple[str, str, str]], wanted: list[str]) -> dict:
    """Write the cats file: every existing catalog as it was, plus ``wanted`` paths and their
    parents that it lacks; returns path -> UUID of all of them. A changed file's previous
    version is kept as ``.cats.txt~`` (as Blender does)."""
    ids = {p: u for u, p, _ in reversed(existing)}
    lines = [f"{u}:{p}:{s}" for u, p, s in existing]
    for p in sorted({q for w in wanted for q in parents(w)} - set(ids)):
        ids[p] = catalog_uuid(p)
        lines.append(f"{ids[p]}:{p}:{p.replace('/', '-')}")
    text = CATS_HEADER.format(version=__version__) + "\n".join(lines) + "\n"
    if path.exists() and path.read_text(encoding="utf-8") != text:
        path.with_name(path.name + "~").write_bytes(path.read_bytes())
    _write_atomic(path, text.encode("utf-8"))
    return ids


def _write_atomic(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)


def _display(path: Path, roots: list[Path]) -> str:
    """``path`` as shown in descriptions: as given when relative, else relative to the
    current folder or to its input root's parent."""
    if not path.is_absolute():
        return path.as_posix()
    for base in (Path.cwd(), *(r.parent for r in roots if path.is_relative_to(r))):
        if path.is_relative_to(base):
            return path.relative_to(base).as_posix()
    return path.name


def _tags(item: Item, kind: str, spec: LibrarySpec) -> tuple[str, ...]:
    found = [*item.folder, *spec.tags, "matfarm", spec.job.sampler if kind == "image"
             else "program", *item.extra.get("tags", ())]
    return tuple(dict.fromkeys(t.strip() for t in found if t.strip()))


def plan(items: list[Item], spec: LibrarySpec, roots: list[Path], ledger: Ledger,
         cats: list[tuple[str, str, str]]) -> list[Planned]:
    """Names, catalogs and tags of every item: finished items keep what the ledger has;
    the others get names unused in their catalog (in input order)."""
    ids = {p: u for u, p, _ in reversed(cats)}
    finished = ledger.done()
    taken = {(a["catalog"], file_stem(a["name"]).lower())
             for e in finished.values() for a in e.get("assets", ())}
    out = []
    for item in items:
        kind: Literal["image", "program"] = (
            "program" if item.path.suffix.lower() in PROGRAM_SUFFIXES else "image")
        tags = _tags(item, kind, spec)
        if spec.catalogs == "tags":
            catalog = safe_part(tags[0]) if tags else DEFAULT_CATALOG
        else:
            catalog = "/".join(item.folder) or DEFAULT_CATALOG
        done = finished.get(item.id)
        if done and done.get("assets"):
            name = done["name"]
        else:
            name = _free_name(readable(item.id.rsplit("/", 1)[-1]), catalog, taken,
                              spec.variants if kind == "program" else 0)
        out.append(Planned(item, kind, name, catalog, ids.get(catalog, catalog_uuid(catalog)),
                           tags, _display(item.path, roots)))
    return out


def _free_name(base: str, catalog: str, taken: set[tuple[str, str]], variants: int) -> str:
    name, i = base, 1
    while any((catalog, file_stem(n).lower()) in taken for n in _names(name, variants)):
        i += 1
        name = f"{base} {i}"
    taken.update((catalog, file_stem(n).lower()) for n in _names(name, variants))
    return name


def _names(name: str, variants: int) -> Iterator[str]:
    yield name
    for i in range(1, variants + 1):
        yield variant_name(name, i)


def variant_name(name: str, i: int) -> str:
    """Variant ``i`` (from 1) of asset ``name``: ``Red Brick v01``."""
    return f"{name} v{i:02d}"


# -- the build ---------------------------------------------------------------------------------

@dataclass
class _Ctx:
    """What every item of one build shares."""

    spec: LibrarySpec
    share: FarmShare
    out: Path
    settings: RenderSettings
    tokenizer: str | None


async def build_library(inputs: list[Path], spec: LibrarySpec, farm: Farm, out: Path,
                        progress: Progress = quiet, retry_failed: bool = False,
                        parallel: int | None = None) -> dict[str, Any]:
    """Build (or resume, or extend) the asset library ``out`` from ``inputs``; returns the
    summary (see :func:`finish`) plus the batch counts.

    Raises:
        InputError: Bad inputs or spec, or ``out`` holds another batch.
    """
    spec.check()
    items = collect(inputs, IMAGE_SUFFIXES + PROGRAM_SUFFIXES)
    check_batch_folder(out / META, "library", msgspec.to_builtins(spec))
    ledger = Ledger(out / META)
    planned = plan(items, spec, inputs, ledger, read_cats(out / CATS_FILE))
    share = FarmShare(farm)
    ctx = _Ctx(spec, share, out, farm.settings_for(spec.job.preset),
               farm.settings.tokenizer if farm.settings is not None else None)
    todo = [p for p in planned if not ledger.finished(p.item.id, retry_failed)]
    if spec.job.sampler == "library" and any(p.kind == "image" for p in todo):
        await _prime_library(share, farm, ctx.settings.threads)
    works = [(p.item.id, _work(ctx, p)) for p in planned]
    outcome = await run_items(works, ledger, parallel or max(1, 2 * farm.pool.size), progress,
                              retry_failed, kind="library", spent=lambda: budget_spent(farm.pool))
    summary = finish(out, ledger, spec)
    return {**summary, "items": outcome.total, **outcome_fields(outcome)}


async def _prime_library(share: FarmShare, farm: Farm, threads: int) -> None:
    """Render the library sampler's materials once, before concurrent image items would each
    render them."""
    with share.item("library-index") as f:
        try:
            await library_renders(f.pool, farm.cache_dir, threads)
        except MatfarmError as err:
            log.warning("library renders failed (image items will fail): %s", err)


def _work(ctx: _Ctx, p: Planned) -> Any:
    async def work() -> dict[str, Any]:
        with ctx.share.item(p.item.id) as item_farm:
            if p.kind == "image":
                return await _image_item(ctx, p, item_farm)
            return await _program_item(ctx, p, item_farm)
    return work


async def _image_item(ctx: _Ctx, p: Planned, farm: Farm) -> dict[str, Any]:
    run_dir = ctx.out / META / "runs" / p.item.id
    run = await run_pipeline(p.item.path, ctx.spec.job, farm, run_dir)
    result = run.result
    if result.best is None:
        raise InputError(f"no valid candidate among {result.n} tried")
    best = result.best
    facts = {"kind": "image", "source": p.source, "sampler": ctx.spec.job.sampler,
             "metric": result.metric, "loss": best.loss, "selected_loss": best.selected_loss,
             "improvement": best.improvement, "origin": best.origin, "seed": ctx.spec.job.seed,
             "n": result.n, "k": result.k, "mcmc_iters": ctx.spec.job.mcmc_iters,
             "run": (run_dir.relative_to(ctx.out)).as_posix(), "matfarm_version": __version__}
    source = run.outputs.best_program
    res = await _export(ctx, farm.pool, p, p.name, source, _description(p.name, facts))
    if not res.valid:
        raise InputError(f"the best material did not export: {res.error_kind}: {res.reason}")
    asset = _keep(ctx, p, p.item.id, p.name, res, facts)
    return {"name": p.name, "kind": "image", "assets": [asset]}


async def _program_item(ctx: _Ctx, p: Planned, farm: Farm) -> dict[str, Any]:
    try:
        source = p.item.path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"{p.item.path}: {err}") from err
    facts = {"kind": "program", "source": p.source, "seed": ctx.spec.job.seed,
             "variant": None, "matfarm_version": __version__}
    res = await _export(ctx, farm.pool, p, p.name, source, _description(p.name, facts),
                        describe=ctx.spec.variants > 0)
    if not res.valid:
        raise InputError(f"{res.error_kind}: {res.reason}")
    assets = [_keep(ctx, p, p.item.id, p.name, res, facts)]
    skipped: list[str] = []
    if ctx.spec.variants and res.graph is not None:
        kept, skipped = await _variants(ctx, p, farm, res)
        assets += kept
    return {"name": p.name, "kind": "program", "assets": assets, "skipped": skipped}


async def _variants(ctx: _Ctx, p: Planned, farm: Farm,
                    base: RenderResult) -> tuple[list[dict[str, Any]], list[str]]:
    """Render the program's variants together; keep the valid ones."""
    from matfarm.materials.mutate import MutationError

    try:
        variants = make_variants(base, p.item.id, ctx.spec.job.seed, ctx.spec.variants,
                                 ctx.tokenizer)
    except MutationError as err:
        return [], [f"variants: {err}"]
    reqs = {}
    for i, (text, facts) in variants.items():
        facts = {"kind": "program", "source": p.source, "seed": ctx.spec.job.seed,
                 "matfarm_version": __version__, **facts}
        reqs[i] = (variant_name(p.name, i), facts)
        farm.pool.submit(("variant", i), _request(ctx, p, reqs[i][0], text,
                                                  _description(reqs[i][0], facts)))
    results = {}
    for _ in reqs:
        (_, i), res = await farm.pool.next()
        results[i] = res
    kept, skipped = [], []
    for i in sorted(results):
        name, facts = reqs[i]
        if results[i].valid:
            kept.append(_keep(ctx, p, f"{p.item.id}-v{i:02d}", name, results[i], facts))
        else:
            skipped.append(f"{name}: {results[i].error_kind}: {results[i].reason}")
    return kept, skipped


def make_variants(base: RenderResult, item_id: str, seed: int, count: int,
                  tokenizer: str | None = None) -> dict[int, tuple[str, dict[str, Any]]]:
    """Variant i (1..count) of a described program: (program text, provenance). The
    generator is seeded with ``(seed, stable_hash(item_id), i)``; the dialect follows the
    program (3.3 in, ``vlmaterial`` out; else ``named``), as ``matfarm mutate`` does.

    Raises:
        MutationError: The material has no parameters to vary.
    """
    import numpy as np

    from matfarm.materials.downgrade import to_33
    from matfarm.materials.mutate import AUG, mutate
    from matfarm.materials.tokens import token_counter
    from matfarm.materials.transpile import write_program

    assert base.graph is not None
    dialect = "vlmaterial" if base.program_graph is not None else "named"
    graph = base.graph.without_reroutes()
    if dialect == "vlmaterial":
        graph = to_33(base.program_graph or graph).graph
    counter = token_counter(tokenizer)

    def text(g: Any) -> str:
        return write_program(g, dialect, g if dialect == "vlmaterial" else None)[0]

    budget = AUG.token_budget or 0
    out = {}
    for i in range(1, count + 1):
        seeds = [seed, stable_hash(item_id), i]
        m = mutate(graph, np.random.default_rng(seeds), AUG,
                   fits=lambda g: counter.count(text(g)) <= budget)
        out[i] = (text(m.graph), {"variant": i, "variant_seed": seeds, "mode": "aug",
                                  "dialect": dialect, "changed": len(m.changed)})
    return out


def _request(ctx: _Ctx, p: Planned, name: str, source: str, description: str,
             describe: bool = False) -> RenderRequest:
    spec = ctx.spec
    asset = AssetInfo(name=name, description=description, tags=p.tags,
                      catalog_id=p.catalog_id, author=spec.author, license=spec.license,
                      copyright=spec.copyright)
    return RenderRequest(request_id=uuid.uuid4().hex, source=source, name=name,
                         settings=ctx.settings, export_blend=True, asset=asset,
                         describe=describe)


async def _export(ctx: _Ctx, pool: Any, p: Planned, name: str, source: str,
                  description: str, describe: bool = False) -> RenderResult:
    pool.submit(("asset", name), _request(ctx, p, name, source, description, describe))
    _, res = await pool.next()
    return res


def _description(name: str, f: dict[str, Any]) -> str:
    """The asset description: where the material came from."""
    if f["kind"] == "image":
        text = (f"{name}: from image {f['source']} ({f['sampler']} sampler, {f['metric']} loss"
                f" {f['loss']:.4g}, MCMC improvement {100 * f['improvement']:.1f} %,"
                f" seed {f['seed']})")
    elif f.get("variant"):
        text = (f"{name}: variant {f['variant']} of program {f['source']} (parameter"
                f" augmentation, seed {f['seed']})")
    else:
        text = f"{name}: program {f['source']}"
    return f"{text}. Made by matfarm {f['matfarm_version']}."


def _keep(ctx: _Ctx, p: Planned, asset_id: str, name: str, res: RenderResult,
          facts: dict[str, Any]) -> dict[str, Any]:
    """Write one asset's .blend and preview; its index entry."""
    file = f"{p.catalog}/{file_stem(name)}.blend"
    preview = f"previews/{asset_id}.jpg"
    _write_atomic(ctx.out / file, res.blend)
    _write_atomic(ctx.out / preview, _thumbnail(res.jpeg))
    return {"id": asset_id, "name": name, "file": file, "catalog": p.catalog,
            "catalog_id": p.catalog_id, "tags": list(p.tags),
            "description": _description(name, facts), "source": p.source,
            "kind": facts["kind"], "sampler": facts.get("sampler"),
            "metric": facts.get("metric"), "loss": facts.get("loss"), "seed": facts["seed"],
            "preview": preview, "author": ctx.spec.author, "license": ctx.spec.license,
            "copyright": ctx.spec.copyright, "provenance": facts}


def _thumbnail(jpeg: bytes) -> bytes:
    from PIL import Image

    with Image.open(io.BytesIO(jpeg)) as img:
        small = img.convert("RGB").resize((PREVIEW_SIZE, PREVIEW_SIZE), Image.LANCZOS)
    buf = io.BytesIO()
    small.save(buf, "JPEG", quality=90)
    return buf.getvalue()


# -- the library's files -----------------------------------------------------------------------

def finish(out: Path, ledger: Ledger, spec: LibrarySpec) -> dict[str, Any]:
    """(Re)write the cats file, ``index.json`` and ``contact.html`` from the ledger; returns
    {assets, catalogs, failures, out}."""
    assets = sorted((a for e in ledger.done().values() for a in e.get("assets", ())),
                    key=lambda a: (a["catalog"], a["name"]))
    ids = write_cats(out / CATS_FILE, read_cats(out / CATS_FILE),
                     sorted({a["catalog"] for a in assets}))
    used = sorted({q for a in assets for q in parents(a["catalog"])})
    catalogs = [{"id": ids[c], "path": c, "simple_name": c.replace("/", "-")} for c in used]
    failures = [{"item": k, "error": v.get("error", "")}
                for k, v in sorted(ledger.failed().items())]
    write_json(out / "index.json", {
        "schema_version": LIBRARY_SCHEMA_VERSION, "matfarm_version": __version__,
        "spec": msgspec.to_builtins(spec), "catalogs": catalogs, "assets": assets,
        "failed": failures})
    _write_atomic(out / "contact.html", contact_sheet(assets).encode("utf-8"))
    return {"assets": len(assets), "catalogs": len(used), "failures": failures,
            "out": str(out)}


def contact_sheet(assets: list[dict[str, Any]]) -> str:
    """A self-contained HTML page: every asset's preview with its name, catalog and loss."""
    cells = []
    for a in assets:
        loss = "" if a.get("loss") is None else f"loss {a['loss']:.4g}"
        cells.append(
            f'<figure><a href="{_href(a["file"])}"><img src="{_href(a["preview"])}"'
            f' alt="{html.escape(a["name"])}" title="{html.escape(a["description"])}"'
            f' width="{PREVIEW_SIZE}" height="{PREVIEW_SIZE}"></a>'
            f'<figcaption><b>{html.escape(a["name"])}</b><br>{html.escape(a["catalog"])}'
            f'<br>{html.escape(loss or a.get("kind", ""))}</figcaption></figure>')
    return ("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>matfarm asset library"
            "</title><style>body{font-family:sans-serif}main{display:grid;grid-template-columns:"
            "repeat(auto-fill,minmax(" + str(PREVIEW_SIZE + 8) + "px,1fr));gap:12px}"
            "figure{margin:0}figcaption{font-size:13px}</style></head><body>\n"
            f"<h1>matfarm asset library: {len(assets)} materials</h1>\n<main>\n"
            + "\n".join(cells) + "\n</main></body></html>\n")


def _href(path: str) -> str:
    return html.escape(urllib.parse.quote(path), quote=True)


def read_library(out: Path, python: str | None = None) -> dict[str, Any]:
    """What Blender finds in the library ``out``: every ``.blend`` file's asset materials with
    their catalogs resolved against the cats file (read in a Blender child).

    Raises:
        InputError: ``out`` is not a folder.
        WorkerError: The Blender child failed.
    """
    from matfarm.settings import Settings
    from matfarm.workers.assets import read_assets

    if not out.is_dir():
        raise InputError(f"{out}: no such folder")
    cats = {u: p for u, p, _ in read_cats(out / CATS_FILE)}
    files = sorted(f for f in out.rglob("*.blend") if META not in f.relative_to(out).parts)
    found = read_assets(files, python or Settings().worker_python)
    assets, errors = [], []
    for f in files:
        entry = found.get(str(f), {})
        rel = f.relative_to(out).as_posix()
        if "error" in entry:
            errors.append({"file": rel, "error": entry["error"]})
        for m in entry.get("materials", ()):
            assets.append({**m, "file": rel, "catalog": cats.get(m["catalog_id"])})
    return {"library": str(out), "catalogs": [{"id": u, "path": p} for u, p in cats.items()],
            "assets": assets, "errors": errors}


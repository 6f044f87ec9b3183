# SPDX-License-Identifier: GPL-3.0-or-later
"""Render every shipped library material at the ranking preset into ``library_renders/``.

    .venv/bin/python materials/data/render_library.py [--check] [--workers 2]

The library sampler ranks all library materials against each job's photo, from renders at
the ranking preset (``jobs.library_index.RANKING_SETTINGS``). They ship with matfarm, so
that a fresh machine does not spend its first job's minutes rendering the library: this
script makes them (1 min 48 s with two workers on a 2-core machine), with a
``manifest.json`` naming each material's render and what the set depends on (the studio
scene's SHA-256 and bpy's version; a set made with others is not used) and each file's
SHA-256 (so a file changed by hand is caught). Renders no
material names any more are removed. ``--check`` only says what is missing or stale and
exits 1 if anything is. ``tests/integration/test_library_renders.py`` fails when the set
is not current and renders a rotating sample again to compare.
"""

from __future__ import annotations

import argparse
import asyncio
import hashlib
import json
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def expected() -> dict[str, str]:
    """``{material key: cache key}`` of every library material at the ranking preset."""
    from matfarm.jobs.library_index import RANKING_SETTINGS, cache_key
    from matfarm.materials.library import entries

    return {e.key: cache_key(e.path.read_text(encoding="utf-8"), RANKING_SETTINGS)
            for e in entries()}


def problems(folder: Path) -> list[str]:
    """What keeps the set in ``folder`` from standing for the library's renders now."""
    from matfarm.jobs.library_index import manifest_mismatch, read_manifest

    manifest = read_manifest(folder)
    if manifest is None:
        return [f"no readable manifest.json in {folder}"]
    out = manifest_mismatch(manifest)
    want = expected()
    if manifest.get("renders") != want:
        have = manifest.get("renders", {})
        out += [f"{m}: no current render" for m, h in want.items() if have.get(m) != h]
        out += [f"{m}: no longer in the library" for m in have if m not in want]
    for m, h in want.items():
        out += [f"{m}: {name} is missing" for name in (f"{h}.jpg", f"{h}.graph.json")
                if not (folder / name).exists()]
    names = {f"{h}{ext}" for h in want.values() for ext in (".jpg", ".graph.json")}
    sums = manifest.get("sha256", {})
    out += [f"{name}: not the file the set was made with (SHA-256)" for name in sorted(names)
            if (folder / name).exists() and sums.get(name) != _sha256(folder / name)]
    out += [f"{p.name}: belongs to no material" for p in folder.iterdir()
            if p.name != "manifest.json" and p.name not in names] if folder.is_dir() else []
    return out


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def write(folder: Path, workers: int) -> None:
    """Render the library afresh (nothing shipped is reused) and write the set."""
    from matfarm.actors.pool import LocalRenderPool
    from matfarm.jobs.library_index import RANKING_SETTINGS, library_renders, studio_depends
    from matfarm.workers.supervisor import WorkerSettings

    want = expected()
    with tempfile.TemporaryDirectory() as tmp:
        pool = LocalRenderPool(workers, WorkerSettings(render=RANKING_SETTINGS))
        try:
            asyncio.run(library_renders(pool, Path(tmp), shipped=None))
        finally:
            pool.close()
        if folder.exists():
            shutil.rmtree(folder)
        folder.mkdir(parents=True)
        for h in want.values():
            for ext in (".jpg", ".graph.json"):
                shutil.copyfile(Path(tmp) / "library" / f"{h}{ext}", folder / f"{h}{ext}")
    manifest = {"about": __doc__.strip().splitlines()[0],
                "settings": RANKING_SETTINGS.replace(threads=0).to_dict(),
                **studio_depends(), "renders": dict(sorted(want.items())),
                "sha256": {p.name: _sha256(p) for p in sorted(folder.iterdir())}}
    (folder / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")


def main() -> None:
    """Write the set, or with ``--check`` report what is not current."""
    from matfarm.jobs.library_index import SHIPPED_DIR

    ap = argparse.ArgumentParser()
    ap.add_argument("--check", action="store_true", help="report, write nothing")
    ap.add_argument("--workers", type=int, default=2, help="Blender render workers")
    args = ap.parse_args()
    if args.workers < 1:
        ap.error(f"--workers must be at least 1, got {args.workers}")
    if args.check:
        found = problems(SHIPPED_DIR)
        sys.stdout.write("".join(f"{p}\n" for p in found) or "current\n")
        raise SystemExit(1 if found else 0)
    write(SHIPPED_DIR, args.workers)
    sys.stderr.write(f"wrote {len(expected())} renders into {SHIPPED_DIR}\n")


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    main()

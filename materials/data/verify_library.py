# SPDX-License-Identifier: GPL-3.0-or-later
"""Render every shipped library material at the default preset and record its validity.

    .venv/bin/python materials/data/verify_library.py [--only KEY ...] \
        > materials/data/library-validity.json   (or --write)

Each material is valid when it renders at the default preset (512x512, the paper's 12,000-byte
JPEG rule). Rendering all of them takes 15-20 minutes on a 2-core machine, so the result is
recorded here, per material, with what it depends on: the SHA-256 of the program, of the
studio (``workers/studio.py``), the preset and bpy's version. ``tests/integration/
test_library.py`` fails for any material whose record is missing or stale (run this again,
``--only`` the changed ones), for any recorded as invalid, and re-renders a rotating sample
each run to check that the records still hold.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import uuid
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUT = Path(__file__).with_name("library-validity.json")


def depends(source: str) -> dict[str, str]:
    """What a material's validity depends on (the record is stale when any differs)."""
    from matfarm.workers import studio

    preset = studio.RenderSettings().replace(threads=0).to_dict()
    return {
        "source_sha256": hashlib.sha256(source.encode()).hexdigest(),
        "studio_sha256": hashlib.sha256(Path(studio.__file__).read_bytes()).hexdigest(),
        "preset": json.dumps(preset, sort_keys=True),
        "bpy": metadata.version("bpy"),
    }


def load() -> dict:
    """The shipped records (``{"materials": {}}`` when there are none)."""
    return json.loads(OUT.read_text()) if OUT.exists() else {"materials": {}}


def main() -> None:
    """Render the materials and print (or write) the records."""
    from matfarm.materials.library import entries
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.studio import RenderSettings
    from matfarm.workers.supervisor import Supervisor, WorkerSettings

    ap = argparse.ArgumentParser()
    ap.add_argument("--only", nargs="*", default=None, help="library keys (others kept)")
    ap.add_argument("--write", action="store_true", help=f"write {OUT.name} in place")
    args = ap.parse_args()
    doc = load()
    records = dict(doc.get("materials", {}))
    keys = {e.key for e in entries()}
    records = {k: v for k, v in records.items() if k in keys}
    todo = [e for e in entries() if args.only is None or e.key in args.only]
    sup = Supervisor(WorkerSettings(render=RenderSettings()))
    try:
        for i, e in enumerate(todo, 1):
            res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=e.source,
                                           settings=RenderSettings()))
            records[e.key] = {**depends(e.source), "valid": res.valid,
                              "jpeg_bytes": len(res.jpeg or b""),
                              "error": "" if res.valid else f"{res.error_kind}: {res.reason}"}
            sys.stderr.write(f"{i}/{len(todo)} {e.key}: {len(res.jpeg or b'')} B"
                             f"{'' if res.valid else ' INVALID'}\n")
    finally:
        sup.close()
    text = json.dumps({"about": __doc__.strip().splitlines()[0],
                       "materials": dict(sorted(records.items()))}, indent=1) + "\n"
    if args.write:
        OUT.write_text(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    main()

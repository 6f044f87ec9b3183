# SPDX-License-Identifier: GPL-3.0-or-later
"""Render every shipped library material at the default preset and record its validity.

    .venv/bin/python materials/data/verify_library.py [--only KEY ...] [--ends] \
        > materials/data/library-validity.json   (or --write)

Each material is valid when it renders at the default preset (512x512, the paper's 12,000-byte
JPEG rule). Rendering all of them takes 15-20 minutes on a 2-core machine, so the result is
recorded here, per material, with what it depends on: the SHA-256 of the program, of the
studio (``workers/studio.py``), the preset and bpy's version. ``tests/integration/
test_library.py`` fails for any material whose record is missing or stale (run this again,
``--only`` the changed ones), for any recorded as invalid, and re-renders a rotating sample
each run to check that the records still hold.

``--ends`` also renders each material with its parameter ranges at their ends: every number
augmentation may move at the low, then at the high end of its reach (``materials.mutate.
at_end``), recorded as ``ends.low`` and ``ends.high`` beside the augmentation's rates.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
OUT = Path(__file__).with_name("library-validity.json")


def depends(source: str) -> dict[str, str]:
    """What a material's validity depends on (the record is stale when any differs)."""
    from matfarm.jobs.library_index import studio_depends
    from matfarm.workers.settings import RenderSettings

    preset = RenderSettings().replace(threads=0).to_dict()
    scene = studio_depends()
    return {
        "source_sha256": hashlib.sha256(source.encode()).hexdigest(),
        "studio_sha256": scene["studio_sha256"],
        "preset": json.dumps(preset, sort_keys=True),
        "bpy": scene["bpy"],
    }


def ends_depend() -> str:
    """What the ends records depend on beyond :func:`depends`: the augmentation's reach."""
    from matfarm.materials.mutate import AUG

    return f"aug ratio {AUG.ratio}, min_amount {AUG.min_amount}"


def load() -> dict:
    """The shipped records (``{"materials": {}}`` when there are none)."""
    return json.loads(OUT.read_text()) if OUT.exists() else {"materials": {}}


def main() -> None:
    """Render the materials and print (or write) the records."""
    from matfarm.materials.library import entries
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.settings import RenderSettings
    from matfarm.workers.supervisor import Supervisor, WorkerSettings

    ap = argparse.ArgumentParser()
    ap.add_argument("--only", nargs="*", default=None, help="library keys (others kept)")
    ap.add_argument("--ends", action="store_true",
                    help="also render every material with its parameters at their range ends")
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
            old = records.get(e.key, {})
            current = all(old.get(k) == v for k, v in depends(e.source).items())
            # with --ends, a material whose own record is current is only described
            again = not (args.ends and current)
            res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=e.source,
                                           settings=RenderSettings(), describe=args.ends,
                                           render=again))
            records[e.key] = {**depends(e.source), **(_verdict(res) if again else {
                k: old[k] for k in ("valid", "jpeg_bytes", "error")})}
            if args.ends:
                records[e.key]["ends"] = _ends(sup, res.graph)
            elif "ends" in old and current:
                records[e.key]["ends"] = old["ends"]
            sys.stderr.write(f"{i}/{len(todo)} {e.key}: {records[e.key]['jpeg_bytes']} B"
                             f"{'' if records[e.key]['valid'] else ' INVALID'}"
                             f"{_ends_line(records[e.key].get('ends'))}\n")
            if args.write:  # as it goes: a long run that stops keeps what it did
                OUT.write_text(_text(records))
    finally:
        sup.close()
    if not args.write:
        sys.stdout.write(_text(records))


def _text(records: dict) -> str:
    return json.dumps({"about": __doc__.strip().splitlines()[0],
                       "materials": dict(sorted(records.items()))}, indent=1) + "\n"


def _verdict(res) -> dict:
    return {"valid": res.valid, "jpeg_bytes": len(res.jpeg or b""),
            "error": "" if res.valid else f"{res.error_kind}: {res.reason}"}


def _ends(sup, graph) -> dict:
    """The material rendered at the low and the high end of its parameters' reach."""
    from matfarm.materials.mutate import ENDS, at_end
    from matfarm.materials.transpile import to_named
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.settings import RenderSettings

    out: dict = {"depends": ends_depend()}
    for end in ENDS:
        res = sup.render(RenderRequest(request_id=uuid.uuid4().hex,
                                       source=to_named(at_end(graph, end)),
                                       settings=RenderSettings()))
        out[end] = _verdict(res)
    return out


def _ends_line(ends: dict | None) -> str:
    if not ends:
        return ""
    return "; ends " + ", ".join(f"{end} {ends[end]['jpeg_bytes']} B"
                                 f"{'' if ends[end]['valid'] else ' INVALID'}"
                                 for end in ("low", "high"))


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    main()

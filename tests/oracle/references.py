# SPDX-License-Identifier: GPL-3.0-or-later
"""Blender 3.4.1's renders of the 3.3 corpus, kept in the repository for the render oracle.

    .venv/bin/python -m tests.oracle.references [--check]

The render oracle (``test_fidelity.py``) compares matfarm's render of every corpus program
with Blender 3.4.1's. Blender 3.4.1's side does not change while the program, the oracle's
scene script, the studio, the settings and the Blender build stay the same, so its renders
are kept in ``references_341/`` with a ``manifest.json`` naming all of that (SHA-256s and
``blender --version``'s first line) and each JPEG's SHA-256. A reference is used only while
everything it names is current; anything else is rendered by Blender 3.4.1 on the spot.
``test_fidelity.py`` fails while the set is not current (naming this command) and renders a
rotating sixth of the corpus again in Blender 3.4.1, which must give the same pixels (not
bytes: Blender 3.4.1 writes each render's time into the JPEG).

Without ``--check`` the set is made again (about a minute: one Blender process); with it, only
what is missing or stale is listed (exit 1 if anything is).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import subprocess
import sys
import tempfile
from functools import cache
from pathlib import Path

from tests.oracle.fidelity import ORACLE_SCRIPT, oracle_binary, render_oracle_many

ROOT = Path(__file__).resolve().parents[2]
REFERENCES = Path(__file__).with_name("references_341")
SAMPLES = 16
RESOLUTION = 256
"""What the references are rendered at: ``test_fidelity.SETTINGS``."""
SCENE_FILES = (ORACLE_SCRIPT, ROOT / "workers" / "studio.py", ROOT / "workers" / "settings.py")


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


@cache
def _blender_version(binary: str) -> str:
    out = subprocess.run([binary, "--version"], capture_output=True, text=True, timeout=60)
    return out.stdout.splitlines()[0].strip() if out.stdout else ""


def depends() -> dict[str, str | int]:
    """What every reference depends on besides its program."""
    binary = oracle_binary()
    return {"blender": _blender_version(binary) if binary else "",
            "samples": SAMPLES, "resolution": RESOLUTION,
            **{f"{p.name}_sha256": _sha256(p.read_bytes()) for p in SCENE_FILES}}


def read_manifest(folder: Path = REFERENCES) -> dict:
    try:
        return json.loads((folder / "manifest.json").read_text())
    except (OSError, ValueError):
        return {}


def current(programs: list[Path], folder: Path = REFERENCES) -> dict[Path, bytes]:
    """The kept references that stand for Blender 3.4.1's renders of ``programs`` now."""
    manifest = read_manifest(folder)
    if manifest.get("depends") != depends():
        return {}
    kept = manifest.get("programs", {})
    out = {}
    for program in programs:
        entry = kept.get(program.stem, {})
        path = folder / f"{program.stem}.jpg"
        if entry.get("program_sha256") != _sha256(program.read_bytes()) or not path.is_file():
            continue
        data = path.read_bytes()
        if entry.get("jpeg_sha256") == _sha256(data):
            out[program] = data
    return out


def problems(programs: list[Path], folder: Path = REFERENCES) -> list[str]:
    """What keeps the kept set from standing for Blender 3.4.1's renders of ``programs``."""
    manifest = read_manifest(folder)
    if not manifest:
        return [f"no readable manifest.json in {folder}"]
    want, have = depends(), manifest.get("depends", {})
    out = [f"made with {k} = {have.get(k)!r}, now {v!r}" for k, v in want.items()
           if have.get(k) != v]
    if out:
        return out
    ok = current(programs, folder)
    return [f"{p.stem}: no current reference" for p in programs if p not in ok]


def oracle_renders(programs: list[Path], out: Path, folder: Path = REFERENCES,
                   timeout: float = 1200) -> tuple[dict[Path, bytes | str], list[Path]]:
    """Blender 3.4.1's render of each program (bytes, or the error as a string): the kept
    reference where it is current, else rendered now; and which were rendered now."""
    got: dict[Path, bytes | str] = dict(current(programs, folder))
    missing = [p for p in programs if p not in got]
    if missing:
        got.update(render_oracle_many([(p, out / f"{p.stem}.jpg") for p in missing],
                                      samples=SAMPLES, resolution=RESOLUTION, timeout=timeout))
    return got, missing


def write(programs: list[Path], folder: Path = REFERENCES) -> list[str]:
    """Render every program in Blender 3.4.1 into ``folder`` with a new manifest; the
    programs that failed (nothing is kept for them)."""
    with tempfile.TemporaryDirectory() as tmp:
        got = render_oracle_many([(p, Path(tmp) / f"{p.stem}.jpg") for p in programs],
                                 samples=SAMPLES, resolution=RESOLUTION, timeout=1800)
    folder.mkdir(parents=True, exist_ok=True)
    for old in folder.glob("*.jpg"):
        old.unlink()
    entries, failed = {}, []
    for program, data in got.items():
        if isinstance(data, str):
            failed.append(f"{program.stem}: {data}")
            continue
        (folder / f"{program.stem}.jpg").write_bytes(data)
        entries[program.stem] = {"program_sha256": _sha256(program.read_bytes()),
                                 "jpeg_sha256": _sha256(data)}
    manifest = {"depends": depends(), "programs": dict(sorted(entries.items()))}
    (folder / "manifest.json").write_text(json.dumps(manifest, indent=1) + "\n")
    return failed


def main(argv: list[str] | None = None) -> int:
    from tests.conftest import CORPUS_33

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="only list what is not current")
    args = ap.parse_args(argv)
    if oracle_binary() is None:
        sys.stderr.write("Debian's Blender 3.4.x is not installed (apt package 'blender')\n")
        return 2
    programs = sorted(CORPUS_33.glob("*.py"))
    if args.check:
        found = problems(programs)
        print("\n".join(found) or f"current: {len(programs)} references")
        return 1 if found else 0
    failed = write(programs)
    print("\n".join(failed) or f"wrote {len(programs)} references to {REFERENCES}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

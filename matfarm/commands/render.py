# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm render PROGRAM.py... --out DIR [--json] [--blend]``.

Each program runs sandboxed in a persistent, supervised Blender worker; the render goes to
``DIR/<name>.jpg`` (and ``DIR/<name>.blend`` with ``--blend``). With ``--json`` one JSON object
per program is printed per line (the DESIGN.md contract). Exit code: 0 when every program is
valid, 1 when some are not, 2 for bad arguments or unreadable files (nothing is rendered then).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import uuid
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any

from matfarm.errors import MatfarmError
from matfarm.settings import load_settings
from matfarm.workers.protocol import AssetInfo, RenderRequest, RenderResult
from matfarm.workers.settings import DENOISERS, DEVICES, ENGINES, PRESETS, RenderSettings

MAX_PROGRAM_BYTES = 1_000_000


def add_render_options(p: argparse.ArgumentParser) -> None:
    """Render-setting options shared by the commands that render."""
    g = p.add_argument_group("render settings")
    g.add_argument("--preset", choices=sorted(PRESETS), default="default",
                   help="starting point for the settings below (default: %(default)s)")
    g.add_argument("--engine", choices=ENGINES)
    g.add_argument("--device", choices=DEVICES)
    g.add_argument("--samples", type=int)
    g.add_argument("--resolution", type=int)
    g.add_argument("--threads", type=int, help="CPU render threads per worker (0 = all)")
    g.add_argument("--denoiser", choices=DENOISERS)
    g.add_argument("--seed", type=int, help="Cycles sampling seed")
    g.add_argument("--view-transform", dest="view_transform")
    g.add_argument("--timeout", dest="timeout_s", type=float, help="seconds per program")
    g.add_argument("--memory-mb", dest="memory_mb", type=int, help="memory limit per worker")


def settings_from_args(args: argparse.Namespace) -> RenderSettings:
    """RenderSettings from a preset plus the options given."""
    fields = ("engine", "device", "samples", "resolution", "threads", "denoiser", "seed",
              "view_transform", "timeout_s", "memory_mb")
    changes = {f: getattr(args, f) for f in fields if getattr(args, f, None) is not None}
    return PRESETS[args.preset].replace(**changes)


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="render material programs in the studio scene",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("programs", nargs="+", type=Path, metavar="PROGRAM.py")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument("--json", action="store_true", help="print one JSON object per program")
    p.add_argument("--blend", action="store_true", help="also write the material as .blend")
    p.add_argument("--asset", action="store_true",
                   help="with --blend: mark the material as an asset with the render as preview")
    p.add_argument("--dialect", choices=("auto", "3.3", "5.0"), default="auto",
                   help="Blender API the programs target (auto: header, else 3.3)")
    p.add_argument("--workers", type=int, default=1, help="parallel Blender workers")
    add_render_options(p)


def _read_programs(paths: list[Path]) -> list[tuple[Path, str]]:
    out = []
    for path in paths:
        if not path.is_file():
            raise SystemExit(f"matfarm render: {path}: no such file")
        if path.stat().st_size > MAX_PROGRAM_BYTES:
            raise SystemExit(f"matfarm render: {path}: larger than {MAX_PROGRAM_BYTES} bytes")
        try:
            out.append((path, path.read_text(encoding="utf-8")))
        except UnicodeDecodeError:
            raise SystemExit(f"matfarm render: {path}: not UTF-8 text") from None
    return out


def _out_names(paths: list[Path]) -> list[str]:
    seen: dict[str, int] = {}
    names = []
    for p in paths:
        stem = "".join(c if c.isalnum() or c in "-_." else "_" for c in p.stem) or "program"
        n = seen.get(stem, 0)
        seen[stem] = n + 1
        names.append(stem if n == 0 else f"{stem}-{n}")
    return names


def run(args: argparse.Namespace) -> int:
    """Render every program; print results; return the exit code."""
    from matfarm.workers.supervisor import Supervisor, WorkerSettings

    try:
        settings = settings_from_args(args)
    except ValueError as err:
        sys.stderr.write(f"matfarm render: {err}\n")
        return 2
    programs = _read_programs(args.programs)
    args.out.mkdir(parents=True, exist_ok=True)
    workers = max(1, min(args.workers, len(programs)))
    if workers > 1 and settings.threads == 0:
        settings = settings.replace(threads=max(1, (os.cpu_count() or 1) // workers))
    env = load_settings()
    wsettings = WorkerSettings.from_settings(env, settings)
    names = _out_names([p for p, _ in programs])
    jobs = list(zip(programs, names, strict=True))
    sups = [Supervisor(wsettings) for _ in range(workers)]
    try:
        for sup in sups:
            sup.start()
        chunks = [jobs[i::workers] for i in range(workers)]
        with ThreadPoolExecutor(workers) as pool:
            done = list(pool.map(lambda sc: [(j, _render_one(sc[0], j, settings, args))
                                             for j in sc[1]], zip(sups, chunks, strict=True)))
    except MatfarmError as err:
        sys.stderr.write(f"matfarm render: {err}\n")
        return 2
    finally:
        for s in sups:
            s.close()
    results = {j[1]: line for chunk in done for j, line in chunk}
    all_valid = True
    for (_path, _), name in jobs:
        line = results[name]
        all_valid &= line["valid"]
        sys.stdout.write((json.dumps(line) if args.json else _human(line)) + "\n")
        sys.stdout.flush()
    return 0 if all_valid else 1


def _render_one(sup: Any, job: tuple[tuple[Path, str], str], settings: RenderSettings,
                args: argparse.Namespace) -> dict[str, Any]:
    (path, source), name = job
    asset = AssetInfo(name=name, description=f"matfarm render of {path.name}") \
        if args.asset else None
    req = RenderRequest(request_id=uuid.uuid4().hex, source=source, name=name,
                        settings=settings, dialect=args.dialect, export_blend=args.blend,
                        asset=asset)
    result: RenderResult = sup.render(req)
    line = {"program": str(path), **result.summary()}
    line["image"] = line["blend"] = None
    if result.jpeg:
        img = args.out / f"{name}.jpg"
        img.write_bytes(result.jpeg)
        line["image"] = str(img)
    if result.blend:
        blend = args.out / f"{name}.blend"
        blend.write_bytes(result.blend)
        line["blend"] = str(blend)
    return line


def _human(line: dict[str, Any]) -> str:
    status = "valid" if line["valid"] else f"INVALID ({line['error_kind']})"
    text = (f"{line['program']}: {status}, {line['jpeg_bytes']} B,"
            f" exec {line['exec_s']:.3f}s render {line['render_s']:.2f}s")
    if line["reason"]:
        text += f" - {line['reason']}"
    if line["compat"]:
        text += f" [{len(line['compat'])} compat rewrites]"
    return text

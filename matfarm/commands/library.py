# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm library build INPUTS... --out LIBRARY_DIR`` and ``matfarm library list LIBRARY_DIR``.

``build`` turns image folders (one material per image, the whole pipeline each) and material
programs (``.py``, rendered as they are plus ``--variants`` parameter-augmented versions) into
a Blender asset library: one ``.blend`` per material, marked as an asset with our render as its
preview, provenance in its description, tags, and catalogs from the folder structure (or each
asset's first tag) in ``blender_assets.cats.txt``; ``index.json`` and ``contact.html`` list
everything. Items run concurrently on one render pool; a failing item is recorded and the rest
go on; the same command again resumes (or extends the library with new inputs) and redoes no
finished material. Add LIBRARY_DIR in Blender under Preferences > File Paths > Asset Libraries.

``list`` opens every ``.blend`` of a library in a Blender child process and prints its assets,
their catalogs (resolved against the cats file) and whether their previews are there.

Exit status: 0 all built (list: all readable), 1 some items failed (list: some files did
not read or an asset has no valid preview), 2 bad arguments.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from matfarm.commands import batchcli
from matfarm.errors import MatfarmError
from matfarm.samplers.registry import SAMPLERS

BLANK_STD = 0.005
"""A preview whose pixels vary less than this (standard deviation, 0..1) is blank."""


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="build or list a Blender asset library of materials",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    actions = p.add_subparsers(dest="library_command", required=True)
    b = actions.add_parser("build", help="generate materials into an asset library")
    b.add_argument("inputs", type=Path, nargs="+", metavar="INPUT",
                   help="image folders or files, material programs (.py) or their folders")
    b.add_argument("--out", type=Path, required=True, metavar="LIBRARY_DIR")
    b.add_argument("--variants", type=int, default=0,
                   help="programs: parameter-augmented variants each (kept when valid)")
    b.add_argument("--catalogs", choices=("folders", "tags"), default="folders",
                   help="catalogs from the input folders (default) or each asset's first tag")
    b.add_argument("--tag", action="append", default=[], dest="tags", metavar="TAG",
                   help="extra tag on every asset (repeatable)")
    b.add_argument("--author", default="", help="asset author")
    b.add_argument("--license", default="", help="asset license (e.g. CC-BY-4.0)")
    b.add_argument("--copyright", default="", help="asset copyright notice")
    b.add_argument("--n", type=int, default=50, help="images: most candidates tried (N)")
    b.add_argument("--k", type=int, default=20, help="images: stop at this many valid (K)")
    b.add_argument("--mcmc-iters", type=int, default=200, help="images: MCMC proposals")
    b.add_argument("--sampler", default="library", choices=SAMPLERS)
    b.add_argument("--model", default=None, metavar="PATH", help="hf/vllm/openai model")
    b.add_argument("--adapter", default=None, metavar="PATH", help="hf/vllm adapter")
    b.add_argument("--metric", default="auto", help="selection metric (auto: style or"
                   " appearance)")
    b.add_argument("--preset", default="default", help="render preset")
    b.add_argument("--seed", type=int, default=0, help="seed of the pipeline and variants")
    batchcli.add_farm_options(b)
    ls = actions.add_parser("list", help="list a library's assets (read with Blender)")
    ls.add_argument("library", type=Path, metavar="LIBRARY_DIR")
    ls.add_argument("--json", action="store_true", help="print JSON")


def run(args: argparse.Namespace) -> int:
    """Run ``library build`` or ``library list``."""
    if args.library_command == "list":
        return _list(args)
    return _build(args)


def _fail(text: str) -> int:
    sys.stderr.write(f"matfarm library: {text}\n")
    return 2


def _spec(args: argparse.Namespace) -> Any:
    from matfarm.jobs.asset_library import LibrarySpec
    from matfarm.jobs.models import JobSpec

    job = JobSpec(n=args.n, k=args.k, mcmc_iters=args.mcmc_iters, sampler=args.sampler,
                  model=args.model, adapter=args.adapter, metric=args.metric,
                  preset=args.preset, seed=args.seed)
    return LibrarySpec(job=job, variants=args.variants, catalogs=args.catalogs,
                       tags=list(args.tags), author=args.author, license=args.license,
                       copyright=args.copyright).check()


def _build(args: argparse.Namespace) -> int:
    import msgspec

    from matfarm.jobs.asset_library import META, build_library
    from matfarm.jobs.batch import IMAGE_SUFFIXES, PROGRAM_SUFFIXES, check_batch_folder, collect

    try:
        spec = _spec(args)
        batchcli.check_farm_options(args)
        collect(args.inputs, IMAGE_SUFFIXES + PROGRAM_SUFFIXES)
        check_batch_folder(args.out / META, "library", msgspec.to_builtins(spec))
    except MatfarmError as err:
        return _fail(str(err))
    summary = batchcli.run_on_farm(
        "library", args, spec.job.preset,
        lambda farm, bar, parallel: build_library(args.inputs, spec, farm, args.out, bar,
                                                  retry_failed=args.retry_failed,
                                                  parallel=parallel))
    if summary is None:
        return 2
    sys.stdout.write(_summary(summary))
    return 1 if summary["failures"] else 0


def _summary(s: dict[str, Any]) -> str:
    out = Path(s["out"])
    lines = [f"library: {s['assets']} assets in {s['catalogs']} catalogs from {s['items']}"
             f" inputs: {s['done']} done, {s['failed']} failed ({s['resumed']} from before)"]
    lines += [f"  failed  {f['item']}: {f['error']}" for f in s["failures"]]
    lines += [f"  library        {out}  (Preferences > File Paths > Asset Libraries)",
              f"  index          {out / 'index.json'}",
              f"  contact sheet  {out / 'contact.html'}"]
    return "\n".join(lines) + "\n"


def preview_status(preview: dict[str, Any]) -> str:
    """``ok``, ``blank`` (no variation) or ``missing`` for an asset's preview statistics."""
    if not preview or not preview.get("size") or min(preview["size"]) == 0:
        return "missing"
    return "ok" if preview.get("std", 0.0) >= BLANK_STD else "blank"


def _list(args: argparse.Namespace) -> int:
    from matfarm.jobs.asset_library import read_library
    from matfarm.settings import load_settings

    try:
        found = read_library(args.library, load_settings().worker_python)
    except MatfarmError as err:
        return _fail(str(err))
    for a in found["assets"]:
        a["preview_status"] = preview_status(a.get("preview", {}))
    bad = found["errors"] or any(a["preview_status"] != "ok" for a in found["assets"])
    if args.json:
        sys.stdout.write(json.dumps(found, indent=2, sort_keys=True) + "\n")
        return 1 if bad else 0
    rows = [(a["catalog"] or f"? {a['catalog_id'] or 'no catalog'}", a["name"],
             f"{a['preview_status']} {'x'.join(map(str, a['preview']['size']))}", a["file"])
            for a in sorted(found["assets"], key=lambda a: (a["catalog"] or "", a["name"]))]
    widths = [max([len(h), *(len(r[i]) for r in rows)]) for i, h in
              enumerate(("catalog", "asset", "preview"))]
    head = ("catalog", "asset", "preview", "file")
    for r in [head, *rows]:
        sys.stdout.write("  ".join(c.ljust(w) for c, w in zip(r, widths, strict=False))
                         + f"  {r[3]}\n")
    for e in found["errors"]:
        sys.stderr.write(f"matfarm library: {e['file']}: {e['error']}\n")
    sys.stdout.write(f"{len(found['assets'])} assets in {len(found['catalogs'])} catalogs,"
                     f" {len(found['errors'])} unreadable files\n")
    return 1 if bad else 0

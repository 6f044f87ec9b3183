# SPDX-License-Identifier: GPL-3.0-or-later
"""Tree oracle, Blender 3.4.1 side: build 3.3-style material programs and save them as .blend.

Usage (one program, or many in one Blender process)::

    blender -b --factory-startup --python tests/oracle/build_blender341.py -- PROGRAM.py OUT.blend
    blender -b --factory-startup --python tests/oracle/build_blender341.py -- \
        --out-dir DIR PROGRAM.py [PROGRAM.py ...]

Each program runs exactly as ``render_blender341.py`` runs it (its ``run_program``: material
"Material", nodes cleared, ``exec``, ``shader_material*``), in a fresh factory state, and the
file is saved with the material alone (fake user; nothing is rendered). With ``--out-dir`` the
file is ``DIR/<program stem>.blend`` and ``DIR/status.json`` maps every stem to ``"ok"`` or the
error, so one broken program does not hide the others.

Exit codes: 0 every file written; 2 bad command line; 3 a program failed (an ``ORACLE-ERROR:``
line per failure). Blender 3.4.1 itself exits 0 on an uncaught exception, hence the explicit
exits.
"""

import argparse
import importlib.util
import json
import os
import sys
import traceback

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))


def parse_args(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    p = argparse.ArgumentParser(prog="build_blender341.py")
    p.add_argument("--out-dir", help="write DIR/<stem>.blend per program and DIR/status.json")
    p.add_argument("paths", nargs="+", help="PROGRAM OUT.blend, or programs with --out-dir")
    try:
        opts = p.parse_args(args)
    except SystemExit:
        sys.exit(2)
    if opts.out_dir is None:
        if len(opts.paths) != 2 or not opts.paths[1].endswith(".blend"):
            print("usage: -- PROGRAM OUT.blend, or -- --out-dir DIR PROGRAM...", flush=True)
            sys.exit(2)
        return [(opts.paths[0], opts.paths[1])], None
    os.makedirs(opts.out_dir, exist_ok=True)
    jobs = [(prog, os.path.join(opts.out_dir, os.path.splitext(os.path.basename(prog))[0]
                                + ".blend")) for prog in opts.paths]
    return jobs, opts.out_dir


def load_runner():
    """``run_program`` of the render oracle, so both oracles run a program the same way."""
    spec = importlib.util.spec_from_file_location("matfarm_oracle_render",
                                                  os.path.join(HERE, "render_blender341.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.run_program


def build_one(run_program, program, out):
    """Run ``program`` in a fresh factory state and save the material alone to ``out``."""
    if os.path.exists(out):
        os.remove(out)  # a failed run must not leave an older file behind
    bpy.ops.wm.read_factory_settings(use_empty=True)
    for material in list(bpy.data.materials):
        bpy.data.materials.remove(material)
    with open(program, encoding="utf-8") as f:
        source = f.read()
    material = run_program(source, os.path.abspath(program))
    material.use_fake_user = True  # an unused material is not written otherwise
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(out), copy=True, compress=False)
    if not os.path.isfile(out):
        raise RuntimeError(f"saving wrote no file at {out}")


def main():
    jobs, out_dir = parse_args(sys.argv)
    run_program = load_runner()
    status = {}
    for program, out in jobs:
        stem = os.path.splitext(os.path.basename(program))[0]
        try:
            build_one(run_program, program, out)
            status[stem] = "ok"
        except Exception as exc:  # noqa: BLE001 - every program error is reported the same way
            first = traceback.format_exception_only(type(exc), exc)[-1].strip().replace("\n", " ")
            status[stem] = first
            print(f"ORACLE-ERROR: {stem}: {first}", flush=True)
            traceback.print_exc(file=sys.stdout)
    if out_dir is not None:
        with open(os.path.join(out_dir, "status.json"), "w", encoding="utf-8") as f:
            json.dump(status, f, indent=1, sort_keys=True)
    sys.stdout.flush()
    sys.exit(0 if all(v == "ok" for v in status.values()) else 3)


if __name__ == "__main__":
    main()

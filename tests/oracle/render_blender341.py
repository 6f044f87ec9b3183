# SPDX-License-Identifier: GPL-3.0-or-later
"""Oracle renderer: run one Blender-3.3-style material program in Debian's Blender 3.4.1.

Usage::

    blender -b --factory-startup --python tests/oracle/render_blender341.py -- \
        PROGRAM.py OUT.jpg [PROGRAM.py OUT.jpg ...] [--samples N] [--resolution R]

Several programs in one call are rendered one after the other, each in a fresh factory
scene (Blender starts once; that is most of an oracle render's time at small sizes).

The studio scene comes from ``workers/studio.py`` and its settings from ``workers/settings.py``
(both loaded by path, so the oracle and matfarm's workers build the very same scene); the
program is then executed the way the paper's ``render.py`` does it (REFERENCE.md section 3.3):
a material named "Material" with an empty node tree, ``exec`` of the source in a fresh
namespace holding ``bpy``, a call of ``shader_material``, and the material on the plane.

Exit codes: 0 all rendered; 2 bad command line; 3 a Python error in any program (one
``ORACLE-ERROR: <program>: <error>`` line each, then the traceback; the other programs are still
rendered). Blender 3.4.1 itself exits 0 on an uncaught exception, hence the explicit exit.
"""

import argparse
import importlib.util
import os
import sys
import traceback

import bpy

WORKERS = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                        "workers"))
STUDIO_PATH = os.path.join(WORKERS, "studio.py")
SETTINGS_PATH = os.path.join(WORKERS, "settings.py")


def parse_args(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    p = argparse.ArgumentParser(prog="render_blender341.py")
    p.add_argument("pairs", nargs="+", metavar="PROGRAM OUT",
                   help="program files and the JPEG each renders to")
    p.add_argument("--samples", type=int, default=16)
    p.add_argument("--resolution", type=int, default=512)
    p.add_argument("--studio", default=STUDIO_PATH, help="path of workers/studio.py")
    p.add_argument("--settings", default=SETTINGS_PATH, help="path of workers/settings.py")
    opts = p.parse_args(args)
    if len(opts.pairs) % 2:
        p.error("programs and outputs come in pairs")
    return opts


def load_by_path(name, path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    # dataclasses looks the defining module up in sys.modules while building the class.
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def run_program(source, filename):
    """Create "Material", run the program on it, return the material."""
    material = bpy.data.materials.new("Material")
    material.use_nodes = True
    material.node_tree.nodes.clear()
    namespace = {"bpy": bpy}
    exec(compile(source, filename, "exec"), namespace)
    func = next(v for k, v in namespace.items() if k.startswith("shader_material"))
    func(material)
    return material


def render_one(studio, settings, program, out):
    """A fresh factory scene, the studio, ``program``'s material, one render to ``out``."""
    if os.path.exists(out):
        os.remove(out)  # a failed run must not leave an older render behind
    scene = studio.build_studio_scene(bpy, settings)  # empties the file first
    with open(program, encoding="utf-8") as f:
        source = f.read()
    material = run_program(source, os.path.abspath(program))
    plane = bpy.data.objects[studio.PLANE_NAME]
    plane.data.materials.clear()
    plane.data.materials.append(material)
    scene.render.filepath = out
    bpy.ops.render.render(write_still=True)
    if not os.path.isfile(out):
        raise RuntimeError(f"render finished but wrote no file at {out}")


def main():
    opts = parse_args(sys.argv)
    failed = False
    try:
        studio = load_by_path("matfarm_studio", opts.studio)
        settings_mod = load_by_path("matfarm_settings", opts.settings)
        settings = settings_mod.RenderSettings(samples=opts.samples, resolution=opts.resolution)
    except Exception as exc:  # noqa: BLE001 - reported like a program error
        print(f"ORACLE-ERROR: studio: {exc}", flush=True)
        sys.exit(3)
    for program, out in zip(opts.pairs[::2], opts.pairs[1::2], strict=True):
        try:
            render_one(studio, settings, program, os.path.abspath(out))
        except Exception as exc:  # noqa: BLE001 - every program error is reported the same way
            first = traceback.format_exception_only(type(exc), exc)[-1].strip().replace("\n", " ")
            print(f"ORACLE-ERROR: {program}: {first}", flush=True)
            traceback.print_exc(file=sys.stdout)
            sys.stdout.flush()
            failed = True
    sys.exit(3 if failed else 0)


if __name__ == "__main__":
    main()

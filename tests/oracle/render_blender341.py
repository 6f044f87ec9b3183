# SPDX-License-Identifier: GPL-3.0-or-later
"""Oracle renderer: run one Blender-3.3-style material program in Debian's Blender 3.4.1.

Usage::

    blender -b --factory-startup --python tests/oracle/render_blender341.py -- \
        PROGRAM.py OUT.jpg [--samples N] [--resolution R]

The studio scene comes from ``workers/studio.py`` (loaded by path, so the oracle and matfarm's
workers build the very same scene); the program is then executed the way the paper's
``render.py`` does it (REFERENCE.md section 3.3): a material named "Material" with an empty node
tree, ``exec`` of the source in a fresh namespace holding ``bpy``, a call of ``shader_material``,
and the material on the plane.

Exit codes: 0 rendered; 2 bad command line; 3 any Python error (one ``ORACLE-ERROR:`` line, then
the traceback). Blender 3.4.1 itself exits 0 on an uncaught exception, hence the explicit exit.
"""

import argparse
import importlib.util
import os
import sys
import traceback

import bpy

STUDIO_PATH = os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workers", "studio.py"))


def parse_args(argv):
    args = argv[argv.index("--") + 1:] if "--" in argv else []
    p = argparse.ArgumentParser(prog="render_blender341.py")
    p.add_argument("program")
    p.add_argument("out")
    p.add_argument("--samples", type=int, default=16)
    p.add_argument("--resolution", type=int, default=512)
    p.add_argument("--studio", default=STUDIO_PATH, help="path of workers/studio.py")
    return p.parse_args(args)


def load_studio(path):
    spec = importlib.util.spec_from_file_location("matfarm_studio", path)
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


def main():
    opts = parse_args(sys.argv)
    out = os.path.abspath(opts.out)
    try:
        if os.path.exists(out):
            os.remove(out)  # a failed run must not leave an older render behind
        studio = load_studio(opts.studio)
        settings = studio.RenderSettings(samples=opts.samples, resolution=opts.resolution)
        scene = studio.build_studio_scene(bpy, settings)
        with open(opts.program, encoding="utf-8") as f:
            source = f.read()
        material = run_program(source, os.path.abspath(opts.program))
        plane = bpy.data.objects[studio.PLANE_NAME]
        plane.data.materials.clear()
        plane.data.materials.append(material)
        scene.render.filepath = out
        bpy.ops.render.render(write_still=True)
        if not os.path.isfile(out):
            raise RuntimeError(f"render finished but wrote no file at {out}")
    except Exception as exc:  # noqa: BLE001 - every program error is reported the same way
        first = traceback.format_exception_only(type(exc), exc)[-1].strip().replace("\n", " ")
        print(f"ORACLE-ERROR: {first}", flush=True)
        traceback.print_exc(file=sys.stdout)
        sys.stdout.flush()
        sys.exit(3)


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-render cost of matfarm's persistent worker, side by side with its floor and the paper's way.

Three ways to render the same programs at the same settings, in one run:

* ``bare``: a warm bpy process that already holds the studio and the material; only
  ``bpy.ops.render.render`` is timed (the floor: nothing but the render);
* ``persistent``: ``Supervisor.render`` round trips (sandbox check, program run, compat, render,
  JPEG clean-up, datablock clean-up, IPC), the way matfarm serves every request;
* ``fresh``: a new Python+bpy process per render that builds the studio, runs the program with a
  plain ``exec`` and renders, as the paper's ``render.py`` does per candidate.

Prints one JSON line per (mode, program) and a summary line with the ratios.

    .venv/bin/python bench/render_worker.py [--repeats 3] [--samples 16] PROGRAM.py...
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

BARE = textwrap.dedent("""
    import sys, time, json
    import bpy
    from matfarm.workers import studio
    from matfarm.workers.execute import execute_program
    settings = studio.RenderSettings(samples=int(sys.argv[1]))
    scene = studio.build_studio_scene(bpy, settings)
    plane = bpy.data.objects[studio.PLANE_NAME]
    out = {}
    for path in sys.argv[3:]:
        mat = bpy.data.materials.new("Material")
        mat.node_tree.nodes.clear()
        plane.data.materials.clear(); plane.data.materials.append(mat)
        execute_program(mat, open(path).read(), "3.3")
        scene.render.filepath = "/tmp/matfarm_bench_bare.jpg"
        times = []
        for _ in range(int(sys.argv[2])):
            t = time.perf_counter()
            bpy.ops.render.render(write_still=True)
            times.append(time.perf_counter() - t)
        out[path] = times
        bpy.data.materials.remove(mat)
    print("BENCH " + json.dumps(out))
""")

FRESH = textwrap.dedent("""
    import sys
    import bpy
    from matfarm.workers import studio
    settings = studio.RenderSettings(samples=int(sys.argv[1]))
    scene = studio.build_studio_scene(bpy, settings)
    mat = bpy.data.materials.new("Material")
    mat.node_tree.nodes.clear()
    plane = bpy.data.objects[studio.PLANE_NAME]
    plane.data.materials.clear(); plane.data.materials.append(mat)
    ns = {"bpy": bpy}
    exec(open(sys.argv[2]).read(), ns)
    ns["shader_material"](mat)
    scene.render.filepath = sys.argv[3]
    bpy.ops.render.render(write_still=True)
""")


def bench_bare(programs: list[Path], samples: int, repeats: int) -> dict[str, list[float]]:
    """Render-call times in one warm process."""
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as fh:
        fh.write(BARE)
    out = subprocess.run([sys.executable, fh.name, str(samples), str(repeats),
                          *map(str, programs)], capture_output=True, text=True, check=True)
    line = next(x for x in out.stdout.splitlines() if x.startswith("BENCH "))
    return json.loads(line[6:])


def bench_persistent(programs: list[Path], samples: int, repeats: int) -> dict[str, list[float]]:
    """Full request round trips through one supervised worker (after one warm-up request)."""
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.studio import RenderSettings
    from matfarm.workers.supervisor import Supervisor, WorkerSettings

    settings = RenderSettings(samples=samples)
    out: dict[str, list[float]] = {}
    with Supervisor(WorkerSettings(render=settings)) as sup:
        sup.start()
        for path in programs:
            src = path.read_text()
            sup.render(RenderRequest(request_id="warm", source=src, settings=settings))
            times = []
            for _ in range(repeats):
                t = time.perf_counter()
                res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=src,
                                               settings=settings))
                times.append(time.perf_counter() - t)
                assert res.jpeg_bytes > 0, res.reason
            out[str(path)] = times
    return out


def bench_fresh(programs: list[Path], samples: int, repeats: int) -> dict[str, list[float]]:
    """A new bpy process per render, as the paper's code does."""
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as fh:
        fh.write(FRESH)
    out: dict[str, list[float]] = {}
    for path in programs:
        times = []
        for _ in range(repeats):
            t = time.perf_counter()
            subprocess.run([sys.executable, fh.name, str(samples), str(path),
                            "/tmp/matfarm_bench_fresh.jpg"], capture_output=True, check=True)
            times.append(time.perf_counter() - t)
        out[str(path)] = times
    return out


def main() -> None:
    """Run the three modes and print JSON lines."""
    ap = argparse.ArgumentParser()
    ap.add_argument("programs", nargs="+", type=Path)
    ap.add_argument("--samples", type=int, default=16)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    import bpy  # noqa: F401 - version for the record

    results = {}
    for mode, fn in (("bare", bench_bare), ("persistent", bench_persistent),
                     ("fresh", bench_fresh)):
        results[mode] = fn(args.programs, args.samples, args.repeats)
        for prog, times in results[mode].items():
            print(json.dumps({"mode": mode, "program": Path(prog).name,
                              "median_s": statistics.median(times), "times_s": times}))
    med = {m: statistics.median([statistics.median(t) for t in r.values()])
           for m, r in results.items()}
    per_prog = {m: {p: statistics.median(t) for p, t in r.items()} for m, r in results.items()}
    over_bare = statistics.median(per_prog["persistent"][p] / per_prog["bare"][p]
                                  for p in per_prog["bare"])
    fresh_over = statistics.median(per_prog["fresh"][p] / per_prog["persistent"][p]
                                   for p in per_prog["bare"])
    print(json.dumps({"summary": True, "blender": ".".join(map(str, bpy.app.version)),
                      "samples": args.samples, "repeats": args.repeats,
                      "programs": len(args.programs), "median_s": med,
                      "persistent_over_bare": over_bare, "fresh_over_persistent": fresh_over}))


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-render cost of matfarm's persistent worker, side by side with its floor and the paper's way.

Three ways to render the same programs at the same settings, in one run:

* ``bare``: a warm bpy process that already holds the studio and the material; only
  ``bpy.ops.render.render`` is timed (the floor: nothing but the render);
* ``persistent``: ``Supervisor.render`` round trips (sandbox check, program run, compat, render,
  JPEG clean-up, datablock clean-up, IPC), the way matfarm serves every request;
* ``fresh``: a new Python+bpy process per render that builds the studio, runs the program (with
  the same sandbox and compat code) and renders: the paper's process model, one Blender launch
  per candidate (``render.py``).

Prints one JSON line per (mode, program) and a summary line with the ratios.

    .venv/bin/python bench/render_worker.py [--repeats 3] [--samples 8] PROGRAM.py...

The three modes are interleaved per program and repeat, so other load on the machine falls on
all three alike.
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
    import sys, time
    import bpy
    from matfarm.workers import settings as settings_mod, studio
    from matfarm.workers.execute import execute_program
    settings = settings_mod.RenderSettings(samples=int(sys.argv[1]))
    scene = studio.build_studio_scene(bpy, settings)
    plane = bpy.data.objects[studio.PLANE_NAME]
    scene.render.filepath = "/tmp/matfarm_bench_bare.jpg"
    mat = None
    print("READY", flush=True)
    for line in sys.stdin:
        cmd, _, arg = line.strip().partition(" ")
        if cmd == "LOAD":
            if mat is not None:
                bpy.data.materials.remove(mat)
            mat = bpy.data.materials.new("Material")
            mat.node_tree.nodes.clear()
            plane.data.materials.clear(); plane.data.materials.append(mat)
            execute_program(mat, open(arg).read(), "3.3")
            print("OK", flush=True)
        elif cmd == "RENDER":
            t = time.perf_counter()
            bpy.ops.render.render(write_still=True)
            print(time.perf_counter() - t, flush=True)
""")

FRESH = textwrap.dedent("""
    import sys
    import bpy
    from matfarm.workers import settings as settings_mod, studio
    from matfarm.workers.execute import execute_program
    settings = settings_mod.RenderSettings(samples=int(sys.argv[1]))
    scene = studio.build_studio_scene(bpy, settings)
    mat = bpy.data.materials.new("Material")
    mat.node_tree.nodes.clear()
    plane = bpy.data.objects[studio.PLANE_NAME]
    plane.data.materials.clear(); plane.data.materials.append(mat)
    execute_program(mat, open(sys.argv[2]).read(), "3.3")
    scene.render.filepath = sys.argv[3]
    bpy.ops.render.render(write_still=True)
""")


class _BareProcess:
    """A warm bpy process that holds one material and times only the render call."""

    def __init__(self, samples: int) -> None:
        with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as fh:
            fh.write(BARE)
        self.proc = subprocess.Popen([sys.executable, fh.name, str(samples)], text=True,
                                     stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL)
        self._expect("READY")

    def _expect(self, prefix: str) -> str:
        while True:
            line = self.proc.stdout.readline()
            if not line:
                raise RuntimeError("bare bpy process died")
            if line.startswith(prefix) or prefix == "":
                return line

    def load(self, path: Path) -> None:
        self.proc.stdin.write(f"LOAD {path}\n")
        self.proc.stdin.flush()
        self._expect("OK")

    def render(self) -> float:
        self.proc.stdin.write("RENDER\n")
        self.proc.stdin.flush()
        while True:
            line = self.proc.stdout.readline()
            try:
                return float(line)
            except ValueError:
                if not line:
                    raise RuntimeError("bare bpy process died") from None

    def close(self) -> None:
        self.proc.stdin.close()
        self.proc.wait(timeout=30)


def _fresh(path: Path, samples: int) -> float:
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as fh:
        fh.write(FRESH)
    t = time.perf_counter()
    subprocess.run([sys.executable, fh.name, str(samples), str(path),
                    "/tmp/matfarm_bench_fresh.jpg"], capture_output=True, check=True)
    return time.perf_counter() - t


def run_interleaved(programs: list[Path], samples: int, repeats: int) -> dict:
    """For each program and repeat: one bare render, one worker request, one fresh process."""
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.settings import RenderSettings
    from matfarm.workers.supervisor import Supervisor, WorkerSettings

    settings = RenderSettings(samples=samples)
    results: dict[str, dict[str, list[float]]] = {"bare": {}, "persistent": {}, "fresh": {}}
    bare = _BareProcess(samples)
    with Supervisor(WorkerSettings(render=settings)) as sup:
        sup.start()
        for path in programs:
            src = path.read_text()
            bare.load(path)
            bare.render()  # warm-up: first render of a material compiles its kernels
            sup.render(RenderRequest(request_id="warm", source=src, settings=settings))
            for mode in results:
                results[mode][str(path)] = []
            for _ in range(repeats):
                results["bare"][str(path)].append(bare.render())
                t = time.perf_counter()
                res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=src,
                                               settings=settings))
                results["persistent"][str(path)].append(time.perf_counter() - t)
                assert res.jpeg_bytes > 0, res.reason
                results["fresh"][str(path)].append(_fresh(path, samples))
    bare.close()
    return results


def main() -> None:
    """Run the three modes and print JSON lines."""
    ap = argparse.ArgumentParser()
    ap.add_argument("programs", nargs="+", type=Path)
    ap.add_argument("--samples", type=int, default=8)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    import bpy  # noqa: F401 - version for the record

    results = run_interleaved(args.programs, args.samples, args.repeats)
    for mode in results:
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

# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``test`` render preset's validity threshold, measured against the default preset.

    .venv/bin/python bench/test_preset.py [--workers 2] [--out bench/results-test-preset-DATE.jsonl]

The paper's validity rule (a JPEG of at least 12,000 bytes) is defined at 512x512. The
``test`` preset (128x128, 2 samples) renders about ten times faster; its own byte threshold
must give the verdicts the default preset gives. This renders programs whose default-preset
verdict is known at the test preset and reports, for every candidate threshold, how many
verdicts agree:

- the library's 179 materials and their 358 range ends (default-preset sizes from
  ``materials/data/library-validity.json``);
- the 37 programs of the 3.3 corpus, rendered at both presets here;
- near-flat programs made here (a noise, Voronoi or wave pattern through a colour ramp of two
  close colours, into a diffuse or Principled BSDF, with contrasts from 0 to 0.4) and flat
  Principled colours, dielectric and metallic, whose specular highlight is all the structure
  they have: many of them are invalid at the default preset, so the invalid side of the
  threshold rests on more than a handful of flat materials. Rendered at both presets.

One JSON row per program (its name, the default-preset bytes and verdict, the test-preset
bytes), then a summary row with the best threshold and its agreement.
"""

from __future__ import annotations

import argparse
import asyncio
import itertools
import json
import sys
import uuid
from datetime import date
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.workers.settings import PRESETS, RenderSettings  # noqa: E402

NEAR_FLAT = """import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    out = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('{bsdf}')
    tex = nodes.new('{tex}')
    ramp = nodes.new('ShaderNodeValToRGB')
    links.new(bsdf.outputs[0], out.inputs[0])
    links.new(ramp.outputs[0], bsdf.inputs[0])
    links.new(tex.outputs[{socket}], ramp.inputs[0])
    tex.inputs[2].default_value = {scale}
    ramp.color_ramp.elements[0].color = [{lo}, {lo}, {lo2}, 1.0]
    ramp.color_ramp.elements[1].color = [{hi}, {hi}, {hi2}, 1.0]
"""
GLOSSY_FLAT = """import bpy
def shader_material(material: bpy.types.Material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    out = nodes.new('ShaderNodeOutputMaterial')
    bsdf = nodes.new('ShaderNodeBsdfPrincipled')
    links.new(bsdf.outputs[0], out.inputs[0])
    bsdf.inputs[0].default_value = {colour}
    bsdf.inputs[6].default_value = {metallic}
    bsdf.inputs[9].default_value = {roughness}
"""
COLOURS = ([0.05, 0.15, 0.6, 1.0], [0.8, 0.8, 0.8, 1.0], [0.5, 0.1, 0.05, 1.0],
           [0.02, 0.02, 0.02, 1.0])
TEXTURES = (("ShaderNodeTexNoise", 0), ("ShaderNodeTexVoronoi", 0), ("ShaderNodeTexWave", 1))
BSDFS = ("ShaderNodeBsdfDiffuse", "ShaderNodeBsdfPrincipled")


def near_flat() -> dict[str, str]:
    """Programs from flat to faintly patterned: ``name: source``."""
    out = {}
    for (tex, socket), bsdf, scale, contrast in itertools.product(
            TEXTURES, BSDFS, (3.0, 12.0), (0.0, 0.02, 0.05, 0.1, 0.2, 0.4)):
        base = 0.25 if bsdf.endswith("Diffuse") else 0.45
        name = f"flat:{tex[13:]}-{bsdf[14:]}-s{scale:g}-c{contrast:g}"
        out[name] = NEAR_FLAT.format(bsdf=bsdf, tex=tex, socket=socket, scale=scale,
                                     lo=base, lo2=base * 0.8, hi=round(base + contrast, 3),
                                     hi2=round((base + contrast) * 0.8, 3))
    for (i, colour), metallic, roughness in itertools.product(
            enumerate(COLOURS), (0.0, 1.0), (0.1, 0.2, 0.35, 0.5)):
        out[f"flat:glossy-c{i}-m{metallic:g}-r{roughness:g}"] = GLOSSY_FLAT.format(
            colour=colour, metallic=metallic, roughness=roughness)
    return out


async def render_sizes(pool, sources: dict[str, str], settings: RenderSettings
                       ) -> dict[str, int | None]:
    """``name: JPEG bytes`` at ``settings`` (None where the program failed to run)."""
    from matfarm.workers.protocol import RenderRequest

    for name, src in sources.items():
        pool.submit(name, RenderRequest(request_id=uuid.uuid4().hex, source=src,
                                        settings=settings))
    sizes = {}
    for _ in sources:
        name, res = await pool.next()
        sizes[name] = len(res.jpeg) if res.jpeg else None
        if res.jpeg is None:
            sys.stderr.write(f"{name}: {res.error_kind}: {res.reason}\n")
    return sizes


def library_sources() -> tuple[dict[str, str], dict[str, int]]:
    """The library's materials and range ends as programs, with their recorded default sizes."""
    from matfarm.materials.library import entries
    from matfarm.materials.mutate import ENDS, at_end
    from matfarm.materials.transpile import to_named
    from matfarm.workers.protocol import RenderRequest
    from matfarm.workers.supervisor import Supervisor, WorkerSettings

    records = json.loads((ROOT / "materials/data/library-validity.json").read_text())["materials"]
    sources, known = {}, {}
    sup = Supervisor(WorkerSettings(render=PRESETS["test"]))
    try:
        for e in entries():
            rec = records[e.key]
            sources[e.key], known[e.key] = e.source, rec["jpeg_bytes"]
            res = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=e.source,
                                           settings=PRESETS["test"], describe=True,
                                           render=False))
            for end in ENDS:
                sources[f"{e.key}@{end}"] = to_named(at_end(res.graph, end))
                known[f"{e.key}@{end}"] = rec["ends"][end]["jpeg_bytes"]
    finally:
        sup.close()
    return sources, known


def best_threshold(rows: list[dict], valid_at: int) -> tuple[int, int]:
    """The test-preset threshold that agrees with the most default-preset verdicts (the
    middle of the widest run of best thresholds), and how many agree."""
    sizes = sorted({r["test_bytes"] for r in rows} | {0})
    scored = [(sum((r["test_bytes"] >= t) == (r["default_bytes"] >= valid_at) for r in rows), t)
              for t in sizes]
    top = max(n for n, _ in scored)
    best = [t for n, t in scored if n == top]
    return best[len(best) // 2], top


def main() -> None:
    from matfarm.actors.pool import LocalRenderPool
    from matfarm.workers.supervisor import WorkerSettings

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path,
                    default=ROOT / "bench" / f"results-test-preset-{date.today()}.jsonl")
    ap.add_argument("--summarise", type=Path, metavar="RESULTS",
                    help="render nothing: summarise the rows of an earlier run against today's"
                         " preset threshold (the file is rewritten with the new summary)")
    args = ap.parse_args()
    if args.summarise:
        rows = [r for r in map(json.loads, args.summarise.read_text().splitlines())
                if not r.get("summary")]
        write(args.summarise, rows)
        return
    test, default = PRESETS["test"], PRESETS["default"]
    sources, known = library_sources()
    fresh = near_flat() | {f"corpus:{p.stem}": p.read_text(encoding="utf-8")
                           for p in sorted((ROOT / "tests/corpus/compat33").glob("*.py"))}
    pool = LocalRenderPool(args.workers, WorkerSettings(render=test.replace(threads=1)))
    try:
        at_test = asyncio.run(render_sizes(pool, sources | fresh, test.replace(threads=1)))
        known |= asyncio.run(render_sizes(pool, fresh, default.replace(threads=1)))
    finally:
        pool.close()
    rows = [{"program": name, "default_bytes": known[name], "test_bytes": at_test[name]}
            for name in sorted(sources | fresh)
            if known.get(name) is not None and at_test.get(name) is not None]
    write(args.out, rows)


def write(out: Path, rows: list[dict]) -> None:
    """The rows and their summary into ``out``; the summary printed."""
    test, default = PRESETS["test"], PRESETS["default"]
    threshold, agree = best_threshold(rows, default.min_jpeg_bytes)
    summary = {"summary": True, "programs": len(rows),
               "invalid_at_default": sum(r["default_bytes"] < default.min_jpeg_bytes
                                         for r in rows),
               "best_threshold": threshold, "agree": agree,
               "preset_threshold": test.min_jpeg_bytes,
               "agree_at_preset_threshold": sum(
                   (r["test_bytes"] >= test.min_jpeg_bytes)
                   == (r["default_bytes"] >= default.min_jpeg_bytes) for r in rows),
               "disagree_at_preset_threshold": [
                   r for r in rows if (r["test_bytes"] >= test.min_jpeg_bytes)
                   != (r["default_bytes"] >= default.min_jpeg_bytes)]}
    with out.open("w") as f:
        for row in rows + [summary]:
            f.write(json.dumps(row) + "\n")
    print(json.dumps(summary, indent=1))


if __name__ == "__main__":
    main()

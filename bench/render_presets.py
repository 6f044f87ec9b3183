# SPDX-License-Identifier: GPL-3.0-or-later
"""Choose the default render preset: speed against noise, and what noise does to the 12 KB rule.

For each candidate setting (Cycles samples, with or without a denoiser) every program is
rendered in one persistent worker; the noise is the RMSE of the decoded render against a
64-sample reference of the same program. Flat (uniform) materials must stay under the 12,000-
byte validity threshold: sampling noise adds JPEG bytes, and a noisy flat colour that passes as
"valid" would break the paper's rule.

    .venv/bin/python bench/render_presets.py PROGRAM.py... > presets.jsonl
"""

from __future__ import annotations

import argparse
import io
import json
import statistics
import uuid
from pathlib import Path

import numpy as np
from PIL import Image

from matfarm.workers.protocol import RenderRequest
from matfarm.workers.settings import RenderSettings
from matfarm.workers.supervisor import Supervisor, WorkerSettings

HEADER = ("import bpy\n\ndef shader_material(material):\n    nodes = material.node_tree.nodes\n"
          "    links = material.node_tree.links\n    out = nodes.new('ShaderNodeOutputMaterial')\n")
FLAT = {
    "flat_diffuse_brown": "b = nodes.new('ShaderNodeBsdfDiffuse')\n"
                          "    b.inputs[0].default_value = [0.5, 0.3, 0.2, 1.0]",
    "flat_diffuse_white": "b = nodes.new('ShaderNodeBsdfDiffuse')\n"
                          "    b.inputs[0].default_value = [0.9, 0.9, 0.9, 1.0]",
    "flat_principled_default": "b = nodes.new('ShaderNodeBsdfPrincipled')",
    "flat_principled_blue": "b = nodes.new('ShaderNodeBsdfPrincipled')\n"
                            "    b.inputs[0].default_value = [0.05, 0.15, 0.6, 1.0]\n"
                            "    b.inputs[9].default_value = 0.2",
    "flat_metal": "b = nodes.new('ShaderNodeBsdfPrincipled')\n"
                  "    b.inputs[6].default_value = 1.0\n    b.inputs[9].default_value = 0.3",
    "flat_glossy": "b = nodes.new('ShaderNodeBsdfGlossy')\n"
                   "    b.inputs[1].default_value = 0.25",
}
CANDIDATES = [("none", s) for s in (1, 2, 4, 8, 16)] + [("oidn", 4), ("oidn", 16)]
REFERENCE_SAMPLES = 64


def _flat_program(body: str) -> str:
    return HEADER + "    " + body + "\n    links.new(b.outputs[0], out.inputs[0])\n"


def _pixels(jpeg: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(jpeg)).convert("RGB"), dtype=np.float64) / 255.0


def main() -> None:
    """Render every program under every candidate and print JSON lines."""
    ap = argparse.ArgumentParser()
    ap.add_argument("programs", nargs="*", type=Path)
    args = ap.parse_args()
    progs = {p.stem: p.read_text() for p in args.programs}
    progs.update({k: _flat_program(v) for k, v in FLAT.items()})
    base = RenderSettings(timeout_s=600)
    with Supervisor(WorkerSettings(render=base)) as sup:
        def render(src: str, settings: RenderSettings):
            return sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=src,
                                            settings=settings))

        refs = {name: _pixels(render(src, base.replace(samples=REFERENCE_SAMPLES)).jpeg)
                for name, src in progs.items()}
        summary = []
        for denoiser, samples in CANDIDATES:
            settings = base.replace(samples=samples, denoiser=denoiser)
            rows = []
            for name, src in progs.items():
                res = render(src, settings)
                rmse = float(np.sqrt(np.mean((_pixels(res.jpeg) - refs[name]) ** 2)))
                row = {"denoiser": denoiser, "samples": samples, "program": name,
                       "flat": name in FLAT, "render_s": res.render_s,
                       "jpeg_bytes": res.jpeg_bytes, "valid": res.valid, "rmse": rmse}
                rows.append(row)
                print(json.dumps(row), flush=True)
            flat = [r for r in rows if r["flat"]]
            tex = [r for r in rows if not r["flat"]] or rows
            summary.append({
                "denoiser": denoiser, "samples": samples,
                "median_render_s": statistics.median(r["render_s"] for r in rows),
                "median_rmse_textured": statistics.median(r["rmse"] for r in tex),
                "max_flat_jpeg_bytes": max(r["jpeg_bytes"] for r in flat),
                "flat_counted_valid": sum(r["valid"] for r in flat),
                "textured_valid": sum(r["valid"] for r in tex), "textured": len(tex)})
        for s in summary:
            print(json.dumps({"summary": True, **s}), flush=True)


if __name__ == "__main__":
    main()

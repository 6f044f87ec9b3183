# SPDX-License-Identifier: GPL-3.0-or-later
"""Fidelity of matfarm (bpy 5.0.1) against Blender 3.4.1 on the 3.3-style corpus.

Each program is rendered by Debian's Blender 3.4.1 (the oracle; same studio, Cycles CPU) and by
matfarm's worker at the same settings; the images are compared (see tests/oracle/fidelity.py
for the measures). Prints one JSON line per program, then the distribution.

    .venv/bin/python bench/fidelity_341.py [--samples 16] [--save DIR] [PROGRAM.py...]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import uuid
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.workers.protocol import RenderRequest  # noqa: E402
from matfarm.workers.settings import RenderSettings  # noqa: E402
from matfarm.workers.supervisor import Supervisor, WorkerSettings  # noqa: E402
from tests.oracle.fidelity import compare, render_oracle  # noqa: E402


def _quantiles(values: list[float]) -> dict[str, float]:
    v = sorted(values)
    pick = lambda q: v[min(len(v) - 1, int(q * (len(v) - 1) + 0.5))]  # noqa: E731
    return {"min": v[0], "p25": pick(0.25), "median": statistics.median(v), "p75": pick(0.75),
            "max": v[-1]}


def main() -> None:
    """Render the corpus both ways and print the comparison."""
    ap = argparse.ArgumentParser()
    ap.add_argument("programs", nargs="*", type=Path)
    ap.add_argument("--samples", type=int, default=16)
    ap.add_argument("--save", type=Path, help="keep both renders side by side here")
    args = ap.parse_args()
    programs = args.programs or sorted((ROOT / "tests/corpus/compat33").glob("*.py"))
    settings = RenderSettings(samples=args.samples)
    rows = []
    with Supervisor(WorkerSettings(render=settings)) as sup, tempfile.TemporaryDirectory() as tmp:
        for prog in programs:
            ours = sup.render(RenderRequest(request_id=uuid.uuid4().hex,
                                            source=prog.read_text(), settings=settings))
            oracle = render_oracle(prog, Path(tmp) / f"{prog.stem}.jpg", samples=args.samples)
            row = {"program": prog.stem, "valid": ours.valid, "jpeg_bytes": ours.jpeg_bytes,
                   "oracle_jpeg_bytes": len(oracle), "compat_rewrites": len(ours.compat)}
            if ours.jpeg:
                row.update(compare(oracle, ours.jpeg))
                if args.save:
                    args.save.mkdir(parents=True, exist_ok=True)
                    (args.save / f"{prog.stem}.341.jpg").write_bytes(oracle)
                    (args.save / f"{prog.stem}.matfarm.jpg").write_bytes(ours.jpeg)
            rows.append(row)
            print(json.dumps(row), flush=True)
    scored = [r for r in rows if "mae" in r]
    print(json.dumps({"summary": True, "programs": len(rows),
                      "valid": sum(r["valid"] for r in rows),
                      **{k: _quantiles([r[k] for r in scored])
                         for k in ("mae", "mae_8px", "corr_8px", "mean_rgb_diff")}}))


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""How usable mutated programs are, and how close the vlmaterial form of current programs is.

For every library material and 3.3 corpus program (or the programs given):

- renders ``--variants`` augmentation variants and as many MCMC proposals at the default
  preset and counts how many are valid (the paper's rule), next to the original's validity;
- for current-API programs (the library), renders the ``vlmaterial`` transpilation and compares
  it with the original render (``tests/oracle/fidelity.py`` measures), listing approximations.

Prints one JSON line per program, then totals.

    .venv/bin/python bench/program_model.py [--variants 2] [--seed 0] [--every 1] [PROGRAM.py...]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import uuid
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from matfarm.materials.library import entries  # noqa: E402
from matfarm.materials.mutate import mutate  # noqa: E402
from matfarm.materials.transpile import write_program  # noqa: E402
from matfarm.workers.protocol import RenderRequest  # noqa: E402
from matfarm.workers.supervisor import Supervisor, WorkerSettings  # noqa: E402
from tests.oracle.fidelity import compare  # noqa: E402


def _req(source: str, **kw) -> RenderRequest:
    return RenderRequest(request_id=uuid.uuid4().hex, source=source, **kw)


def main() -> None:
    """Run the measurement."""
    ap = argparse.ArgumentParser()
    ap.add_argument("programs", nargs="*", type=Path)
    ap.add_argument("--variants", type=int, default=2)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--every", type=int, default=1, help="take every n-th program")
    args = ap.parse_args()
    programs = args.programs or ([e.path for e in entries()]
                                 + sorted((ROOT / "tests/corpus/compat33").glob("*.py")))
    programs = programs[::args.every]
    totals = {"aug": [0, 0], "mcmc": [0, 0]}
    corr = []
    with Supervisor(WorkerSettings()) as sup:
        for i, path in enumerate(programs):
            original = sup.render(_req(path.read_text(), describe=True))
            row = {"program": path.stem, "original_valid": original.valid}
            three3 = original.program_graph is not None
            for mode in ("aug", "mcmc"):
                ok = 0
                for k in range(args.variants):
                    rng = np.random.default_rng([args.seed, i, k, mode == "mcmc"])
                    base = original.program_graph if three3 else original.graph
                    m = mutate(base, rng, mode)
                    text, _ = write_program(m.graph, "vlmaterial" if three3 else "named",
                                            m.graph if three3 else None)
                    ok += sup.render(_req(text)).valid
                row[f"{mode}_valid"] = ok
                totals[mode][0] += ok
                totals[mode][1] += args.variants
            if not three3:
                text, notes = write_program(original.graph, "vlmaterial")
                again = sup.render(_req(text))
                row.update(vlmaterial=compare(original.jpeg, again.jpeg),
                           approximations=len(notes))
                corr.append(row["vlmaterial"]["corr_8px"])
            sys.stdout.write(json.dumps(row) + "\n")
            sys.stdout.flush()
    summary = {f"{m}_valid_rate": t[0] / t[1] for m, t in totals.items() if t[1]}
    summary.update({f"{m}_renders": t[1] for m, t in totals.items()})
    if corr:
        summary.update(vlmaterial_corr_8px_median=statistics.median(corr),
                       vlmaterial_corr_8px_min=min(corr),
                       vlmaterial_over_095=sum(c > 0.95 for c in corr), library=len(corr))
    sys.stdout.write(json.dumps({"summary": summary}) + "\n")


if __name__ == "__main__":
    main()

# SPDX-License-Identifier: GPL-3.0-or-later
"""Make the bundled example input: a library material rendered at other parameters.

    .venv/bin/python scripts/make_example_image.py [OUT.jpg]

Takes ``brick/red_brick_running_bond``, moves it by four MCMC-mode steps (seed 11: about 10 % of
its parameters each, +-20 %), renders it at the default preset and writes
``examples/images/brick_variant.jpg``. The quickstart job then has to find the material again
and refine it towards the image.
"""

from __future__ import annotations

import sys
import uuid
from pathlib import Path

import numpy as np

from matfarm.materials.library import entries
from matfarm.materials.mutate import mutate
from matfarm.materials.transpile import to_named
from matfarm.workers.protocol import RenderRequest
from matfarm.workers.supervisor import Supervisor

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    """Render and write the example image."""
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "examples/images/brick_variant.jpg"
    entry = next(e for e in entries() if e.key == "brick/red_brick_running_bond")
    with Supervisor() as sup:
        res = sup.render(RenderRequest(request_id=uuid.uuid4().hex,
                                       source=entry.path.read_text(), render=False,
                                       describe=True))
        rng, graph, changed = np.random.default_rng(11), res.graph, set()
        for _ in range(4):
            step = mutate(graph, rng, "mcmc")
            graph, changed = step.graph, changed | set(step.changed)
        img = sup.render(RenderRequest(request_id=uuid.uuid4().hex, source=to_named(graph)))
    if not img.valid:
        raise SystemExit(f"the variant did not render validly: {img.reason}")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(img.jpeg)
    sys.stdout.write(f"{out} ({len(changed)} parameters changed)\n")


if __name__ == "__main__":
    main()

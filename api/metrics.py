# SPDX-License-Identifier: GPL-3.0-or-later
"""``/metrics`` (operators): the cluster's state and the store's counters in Prometheus's text
format."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, Depends
from fastapi.responses import Response

from matfarm.api.deps import Context, ctx, operator
from matfarm.api.errors import ERROR_RESPONSES
from matfarm.jobs.counters import RENDER_BUCKETS

router = APIRouter(responses=ERROR_RESPONSES)


@router.get("/metrics", summary="Prometheus metrics (operators)")
def metrics(c: Context = Depends(ctx), who: tuple[str, str] = Depends(operator)) -> Any:
    return Response(_prometheus(c.cluster_state(), c.store.counters()),
                    media_type="text/plain; version=0.0.4")


def _prometheus(state: dict[str, Any], counters: dict[str, float]) -> str:
    lines = ["# HELP matfarm_queue_depth Jobs waiting for a runner.",
             "# TYPE matfarm_queue_depth gauge"]
    lines += [f'matfarm_queue_depth{{priority="{p}"}} {n}'
              for p, n in state["queue_depth"].items()]
    lines += ["# HELP matfarm_jobs Jobs by state.", "# TYPE matfarm_jobs gauge"]
    lines += [f'matfarm_jobs{{state="{s}"}} {n}' for s, n in state["jobs_by_state"].items()]
    lines += ["# HELP matfarm_workers Render workers.", "# TYPE matfarm_workers gauge",
              f"matfarm_workers {state['workers']}",
              "# HELP matfarm_worker_utilisation Busy share of the render workers.",
              "# TYPE matfarm_worker_utilisation gauge",
              f"matfarm_worker_utilisation {state['utilisation']:.4f}",
              "# HELP matfarm_render_seconds Render latency.",
              "# TYPE matfarm_render_seconds histogram"]
    for bound in (*RENDER_BUCKETS, "+Inf"):
        lines.append(f'matfarm_render_seconds_bucket{{le="{bound}"}} '
                     f'{int(counters.get(f"render_bucket:{bound}", 0))}')
    lines += [f"matfarm_render_seconds_sum {counters.get('render_seconds_sum', 0.0)}",
              f"matfarm_render_seconds_count {int(counters.get('render_bucket:+Inf', 0))}",
              "# HELP matfarm_candidates_total Candidates the samplers produced.",
              "# TYPE matfarm_candidates_total counter",
              f"matfarm_candidates_total {counters.get('candidates', 0.0)}",
              "# HELP matfarm_sampler_seconds_total Time jobs waited for their samplers"
              " (candidates_total / this: sampler throughput).",
              "# TYPE matfarm_sampler_seconds_total counter",
              f"matfarm_sampler_seconds_total {counters.get('sampler_seconds', 0.0)}",
              "# HELP matfarm_renders_total Renders finished.",
              "# TYPE matfarm_renders_total counter",
              f"matfarm_renders_total {counters.get('renders', 0.0)}",
              "# HELP matfarm_renders_reused_total Renders a resumed job took from disk.",
              "# TYPE matfarm_renders_reused_total counter",
              f"matfarm_renders_reused_total {counters.get('renders_reused', 0.0)}"]
    return "\n".join(lines) + "\n"

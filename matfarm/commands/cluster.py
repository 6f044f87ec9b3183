# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm cluster status|scale --server URL --token T``: watch and size the render farm.

``status`` prints the cluster (``GET /v1/cluster``: workers, load, queue, runners, and the
render pool's autoscaling bounds) as a table, or as JSON with ``--json``. ``scale --workers N``
asks the runners for N render workers (``POST /v1/cluster/pool``; ignored while autoscaling is
on); ``scale --min A --max B`` turns autoscaling on between A and B workers
(``PUT /v1/cluster/autoscale``); ``scale --autoscale off`` turns it off (the pool stays at its
size, or goes to the ``--workers`` size). Needs an operator token (``--token`` or
``MATFARM_TOKEN``). docs/scaling.md describes the policy.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from matfarm.commands.submit import _call
from matfarm.errors import MatfarmError

PACE = ("up_cooldown_s", "down_cooldown_s", "idle_s", "target_wait_s")


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="show or size the render farm (operators)",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    actions = p.add_subparsers(dest="action", required=True)
    status = actions.add_parser("status", help="workers, load, queue and runners")
    status.add_argument("--json", action="store_true", help="print the JSON object")
    scale = actions.add_parser("scale", help="set the pool size or its autoscaling bounds")
    scale.add_argument("--workers", type=int, default=None, help="a fixed pool size")
    scale.add_argument("--min", type=int, default=None, help="autoscaling: fewest workers")
    scale.add_argument("--max", type=int, default=None, help="autoscaling: most workers")
    scale.add_argument("--autoscale", choices=("on", "off"), default=None,
                       help="turn autoscaling on or off (on is implied by --min/--max)")
    scale.add_argument("--pool", default="render", help="the pool (default: render)")
    for q in (status, scale):
        q.add_argument("--server", default="http://127.0.0.1:8000")
        q.add_argument("--token", default=None, help="API token (default: MATFARM_TOKEN)")


def _json(args: argparse.Namespace, method: str, path: str, body: Any = None) -> Any:
    data = None if body is None else json.dumps(body).encode()
    headers = {"Content-Type": "application/json"} if data is not None else None
    with _call(args, method, path, data, headers) as resp:
        return json.loads(resp.read())


def _status(args: argparse.Namespace) -> None:
    state = _json(args, "GET", "/v1/cluster")
    state["autoscale"] = _json(args, "GET", "/v1/cluster/autoscale?pool=render")
    if args.json:
        sys.stdout.write(json.dumps(state, indent=2) + "\n")
        return
    sys.stdout.write(_table(state))


def _table(state: dict[str, Any]) -> str:
    auto = state["autoscale"]
    mode = f"on, {auto['min']}..{auto['max']} workers" if auto["enabled"] else "off"
    lines = [f"workers {state['workers']} (desired {state['desired_workers'] or '-'}), "
             f"busy {state['busy']}, utilisation {state['utilisation']:.0%}",
             f"autoscaling of the render pool: {mode}",
             "queue: " + "  ".join(f"{p} {n}" for p, n in state["queue_depth"].items()),
             "jobs: " + "  ".join(f"{s} {n}" for s, n in state["jobs_by_state"].items()),
             f"{'runner':<36} {'workers':>7} {'busy':>4} {'jobs':>4} {'finished':>8}"
             f"  {'isolation':<9}  autoscale"]
    for r in state["runners"]:
        scaling = r.get("autoscale") or {}
        note = f"{scaling['desired']} ({scaling['reason']})" if scaling else "-"
        lines.append(f"{r['id']:<36} {r['workers']:>7} {r['busy']:>4} {len(r['jobs']):>4} "
                     f"{r['finished']:>8}  {r.get('isolation') or 'unknown':<9}  {note}")
    return "\n".join(lines) + "\n"


def _scale(args: argparse.Namespace) -> None:
    bounds = args.min is not None or args.max is not None
    if args.workers is None and not bounds and args.autoscale is None:
        raise MatfarmError("say --workers N, --min A --max B, or --autoscale on|off")
    out: dict[str, Any] = {}
    if bounds or args.autoscale is not None:
        now = _json(args, "GET", f"/v1/cluster/autoscale?pool={args.pool}")
        body = {"pool": args.pool, "min": now["min"] if args.min is None else args.min,
                "max": now["max"] if args.max is None else args.max,
                "enabled": args.autoscale != "off",
                **{k: now[k] for k in PACE if k in now}}  # keep the pace operators set
        out["autoscale"] = _json(args, "PUT", "/v1/cluster/autoscale", body)
    if args.workers is not None:
        out.update(_json(args, "POST", "/v1/cluster/pool", {"workers": args.workers}))
        auto = out.get("autoscale") or _json(args, "GET", "/v1/cluster/autoscale?pool=render")
        if auto["enabled"]:
            sys.stderr.write("matfarm cluster: autoscaling is on; the runners follow it, not"
                             " --workers, until it is turned off (--autoscale off)\n")
    sys.stdout.write(json.dumps(out, indent=2) + "\n")


def run(args: argparse.Namespace) -> int:
    """0 on success; 2 on errors."""
    from matfarm.settings import load_settings

    args.token = args.token or load_settings().api_token
    try:
        if not args.token:
            raise MatfarmError("an API token is needed (--token or MATFARM_TOKEN)")
        if args.action == "status":
            _status(args)
        else:
            _scale(args)
    except MatfarmError as err:
        sys.stderr.write(f"matfarm cluster {args.action}: {err}\n")
        return 2
    return 0

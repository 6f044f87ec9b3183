# SPDX-License-Identifier: GPL-3.0-or-later
"""Load on the job service: many small jobs submitted at once, API latency under that load.

Starts a real service (redis-server, ``matfarm serve --no-runner``, ``matfarm runner``; the
same processes as tests/service.py), then submits ``--jobs`` jobs from ``--clients`` threads
at once (tiny budgets: 1 candidate, no MCMC, the draft preset) while other threads poll job
status, and waits until every job has ended. Checks that nothing was lost or duplicated: every
submitted id exists, ended ``done``, was started by a runner exactly once (``attempts``), has
exactly one terminal ``state`` event, and its result.json is there; and that the queue is empty
at the end. Reports submit and status latency percentiles (p50, p90, p99, max) and throughput.

With ``--soak`` the runner's Blender children are never recycled (``MATFARM_MAX_RENDERS`` and
``MATFARM_RECYCLE_RSS_MB`` set out of reach) and their resident memory is sampled from /proc
throughout, so a long run shows whether a worker's memory stays flat over all its renders:
per child, the RSS after its warm-up (the first 10 % of its samples), at the end, and the most.

    .venv/bin/python bench/load.py [--jobs 200] [--clients 16] [--workers 2] [--max-jobs 4]
        [--spec '{"n": 1, "k": 1, "mcmc_iters": 0, "preset": "draft"}'] [--soak]
        [--results bench/results-load-DATE.jsonl]
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import json
import os
import random
import signal
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
EXAMPLE = ROOT / "examples" / "images" / "brick_variant.jpg"
TINY = {"n": 1, "k": 1, "mcmc_iters": 0, "preset": "draft"}


def percentiles(values: list[float]) -> dict[str, float]:
    """p50, p90, p99 and max of ``values`` (seconds)."""
    if not values:
        return {}
    ordered = sorted(values)

    def at(q: float) -> float:
        return ordered[min(len(ordered) - 1, int(q * len(ordered)))]
    return {"n": len(values), "p50": at(0.50), "p90": at(0.90), "p99": at(0.99),
            "max": ordered[-1], "mean": statistics.fmean(values)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=200)
    ap.add_argument("--clients", type=int, default=16)
    ap.add_argument("--pollers", type=int, default=4)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--max-jobs", type=int, default=4)
    ap.add_argument("--timeout", type=float, default=3600.0)
    ap.add_argument("--spec", type=json.loads, default=TINY, help="each job's spec (JSON)")
    ap.add_argument("--soak", action="store_true",
                    help="no worker recycling; sample the Blender children's memory")
    ap.add_argument("--results", type=Path, default=None)
    args = ap.parse_args()

    from tests.service import Service

    root = Path(tempfile.mkdtemp(prefix="matfarm-load-"))
    if args.soak:
        os.environ.update(MATFARM_MAX_RENDERS=str(10**9), MATFARM_RECYCLE_RSS_MB=str(10**6))
    svc = Service(root)
    os.killpg(svc.runner.pid, signal.SIGTERM)  # the fixture's runner has one worker
    svc.runner.wait(timeout=60)
    svc.runner = svc._spawn(["runner", "--workers", str(args.workers), "--max-jobs",
                             str(args.max_jobs)], "runner")
    try:
        row = run_load(svc, args)
    finally:
        svc.close()
    line = json.dumps(row, sort_keys=True)
    sys.stdout.write(line + "\n")
    if args.results:
        with open(args.results, "a", encoding="utf-8") as f:
            f.write(line + "\n")


def run_load(svc, args) -> dict:
    """Submit, poll, wait; the measurements and the loss checks."""
    token = svc.token(name="load")
    image = EXAMPLE.read_bytes()
    submit_s: list[float] = []
    status_s: list[float] = []
    ids: list[str] = []
    lock = threading.Lock()
    stop = threading.Event()

    def submit(i: int) -> None:
        spec = json.dumps({**args.spec, "seed": i})
        t0 = time.perf_counter()
        resp = svc.request("POST", "/v1/jobs", token, files={"image": image},
                           data={"spec": spec}, headers={"Idempotency-Key": f"load-{i}"})
        elapsed = time.perf_counter() - t0
        if resp.status_code != 201:
            raise RuntimeError(f"submit {i}: {resp.status_code} {resp.text}")
        with lock:
            submit_s.append(elapsed)
            ids.append(resp.json()["id"])

    def poll() -> None:
        rng = random.Random(threading.get_ident())
        while not stop.is_set():
            with lock:
                pick = rng.choice(ids) if ids else None
            if pick is None:
                time.sleep(0.05)
                continue
            t0 = time.perf_counter()
            resp = svc.request("GET", f"/v1/jobs/{pick}", token)
            elapsed = time.perf_counter() - t0
            if resp.status_code == 200:
                with lock:
                    status_s.append(elapsed)
            time.sleep(0.05)

    ended: dict[str, str] = {}
    memory: dict[int, list[tuple[float, float]]] = {}
    t_start = time.monotonic()
    with cf.ThreadPoolExecutor(args.clients + args.pollers + 1) as pool:
        pollers = [pool.submit(poll) for _ in range(args.pollers)]
        pollers.append(pool.submit(sample_memory, memory, t_start, stop, svc.runner.pid))
        list(pool.map(submit, range(args.jobs)))
        t_submitted = time.monotonic()
        wait_all(svc, ids, ended, args.jobs, args.timeout)
        stop.set()
        for p in pollers:
            p.result(timeout=60)
    wall = time.monotonic() - t_start
    return {"bench": "load", "date": time.strftime("%Y-%m-%d"), "jobs": args.jobs,
            "clients": args.clients, "workers": args.workers, "max_jobs": args.max_jobs,
            "spec": args.spec, "soak": args.soak, "renders": renders(svc, ids),
            "worker_memory": memory_summary(memory),
            "submit_wall_s": t_submitted - t_start, "wall_s": wall,
            "jobs_per_min": 60 * len(ended) / wall, "submit_latency_s": percentiles(submit_s),
            "status_latency_s": percentiles(status_s), **losses(svc, ids, ended, args.jobs)}


def sample_memory(memory: dict[int, list[tuple[float, float]]], t_start: float,
                  stop: threading.Event, runner: int, every_s: float = 10.0) -> None:
    """Append (seconds since start, RSS MiB) per child of ``runner`` every ``every_s`` until
    ``stop``."""
    from tests.procs import blender_children

    while not stop.wait(every_s):
        now = time.monotonic() - t_start
        for pid, rss in blender_children(runner).items():
            memory.setdefault(pid, []).append((now, rss))


def memory_summary(memory: dict[int, list[tuple[float, float]]]) -> dict:
    """Per child: life span sampled, RSS after warm-up (first 10 % of samples), last, max."""
    children = []
    for pid, samples in sorted(memory.items()):
        warm = samples[len(samples) // 10]
        children.append({"pid": pid, "first_s": samples[0][0], "last_s": samples[-1][0],
                         "samples": len(samples), "rss_warm_mb": warm[1],
                         "rss_last_mb": samples[-1][1],
                         "rss_max_mb": max(r for _, r in samples),
                         "drift_mb": samples[-1][1] - warm[1]})
    return {"children_seen": len(children), "children": children}


def renders(svc, ids: list[str]) -> dict:
    """Renders the jobs asked for, from their result.json: candidates, MCMC proposals and the
    export of the best (the library's ranking renders are cached and not counted)."""
    candidates = proposals = exports = 0
    for job_id in ids:
        path = svc.store.folder(job_id) / "result.json"
        if not path.is_file():
            continue
        result = json.loads(path.read_text())
        candidates += len(result.get("candidates") or [])
        proposals += len(result.get("mcmc") or [])
        exports += result.get("best") is not None
    return {"candidates": candidates, "mcmc": proposals, "exports": exports,
            "total": candidates + proposals + exports}


def wait_all(svc, ids: list[str], ended: dict[str, str], expected: int,
             timeout: float) -> None:
    """Fill ``ended`` (id -> terminal state) until every job has ended or ``timeout``."""
    deadline = time.monotonic() + timeout
    while len(ended) < expected and time.monotonic() < deadline:
        for job_id in list(ids):
            if job_id not in ended:
                rec = svc.store.get(job_id)
                if rec is not None and rec.state in ("done", "failed", "cancelled"):
                    ended[job_id] = rec.state
        time.sleep(1.0)


def losses(svc, ids: list[str], ended: dict[str, str], expected: int) -> dict:
    """What was lost or duplicated (the goal: all zeros)."""
    states: dict[str, int] = {}
    for state in ended.values():
        states[state] = states.get(state, 0) + 1
    reruns = terminal_events = missing_results = 0
    for job_id in ids:
        rec = svc.store.get(job_id)
        reruns += rec is not None and rec.attempts != 1
        events = svc.store.events(job_id, "0", 10000)
        terminal = [e for e in events if e[1] == "state" and
                    e[2].get("state") in ("done", "failed", "cancelled")]
        terminal_events += len(terminal) != 1
        missing_results += not (svc.store.folder(job_id) / "result.json").is_file()
    return {"submitted": len(ids), "distinct": len(set(ids)), "lost": expected - len(ended),
            "states": states, "started_more_than_once": reruns,
            "not_exactly_one_end_event": terminal_events, "missing_results": missing_results,
            "queue_left": sum(svc.store.queue_depth().values())}


if __name__ == "__main__":
    main()

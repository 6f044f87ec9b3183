# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm serve`` (the API, a runner and, if needed, a local Redis) and ``matfarm runner``.

``matfarm serve [--host 127.0.0.1] [--port 8000] [--workers W] [--max-jobs J] [--no-runner]``
starts its own ``redis-server`` under ``MATFARM_DATA_DIR/redis`` (AOF on, Unix socket
``redis.sock`` only, no TCP) when no ``MATFARM_REDIS_URL`` is set, a runner process (``matfarm
runner``), and the HTTP API with the web UI at ``http://HOST:PORT/``. That Redis and the runner
end with the service, however it ends (even SIGKILL); a second service on the same data folder
refuses to start while the first runs. Stopping it (Ctrl-C, SIGTERM) stops the runner without
ending its jobs: the next runner resumes them. A hangup (SIGHUP) counts as SIGTERM.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import signal
import subprocess
import sys
from typing import Any

from matfarm.errors import MatfarmError


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    if name == "runner":
        p = sub.add_parser(name, help="run queued jobs on the farm (part of serve)")
    else:
        p = sub.add_parser(name, help="the job service: API, web UI, runner, local Redis",
                           description=__doc__,
                           formatter_class=argparse.RawDescriptionHelpFormatter)
        p.add_argument("--host", default="127.0.0.1")
        p.add_argument("--port", type=int, default=8000)
        p.add_argument("--no-runner", action="store_true",
                       help="API only (runners started elsewhere)")
    p.add_argument("--workers", type=int, default=None,
                   help="render workers (default: one per 4 cores)")
    p.add_argument("--max-jobs", type=int, default=2, help="jobs run at once per runner")


def run(args: argparse.Namespace) -> int:
    """Serve until stopped."""
    from matfarm.api.service import service_store
    from matfarm.settings import load_settings
    from matfarm.workers.isolation import resolve

    env = load_settings()
    try:
        if env.ray_address is None:  # the Blender children run on this machine
            resolve(env.isolation)  # strict asked for and not possible: refuse to start
        own = args.command != "runner"
        with service_store(env, own=own, command=f"matfarm {args.command}") as store:
            if args.command == "runner":
                return _runner(env, store, args)
            return _serve(env, store, args)
    except MatfarmError as err:
        sys.stderr.write(f"matfarm {args.command}: {err}\n")
        return 2


def _runner(env: Any, store: Any, args: argparse.Namespace) -> int:
    from matfarm.cluster.connect import disconnect
    from matfarm.farm import FarmPlan, build_runner
    from matfarm.jobs.store import give_up_retries

    runner = build_runner(env, store, FarmPlan(workers=args.workers, jobs=args.max_jobs))
    stop = asyncio.Event()

    async def main() -> None:
        loop = asyncio.get_running_loop()

        def stopping(*_: Any) -> None:
            # A plain handler, not the loop's: it runs even while the loop is blocked in a
            # store call that retries a Redis that is gone; those calls then give up at once.
            give_up_retries()
            loop.call_soon_threadsafe(stop.set)

        # SIGHUP too, whatever disposition was inherited (nohup ignores it): a closed terminal
        # stops the runner as cleanly as Ctrl-C
        for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
            signal.signal(sig, stopping)
        await runner.run(stop)

    try:
        asyncio.run(main())
    finally:
        runner.shared.close()
        disconnect()
    return 0


def _serve(env: Any, store: Any, args: argparse.Namespace) -> int:
    import uvicorn

    from matfarm.api.app import ApiSettings, create_app
    from matfarm.api.localredis import tie_to_parent

    runner = None
    if not args.no_runner:
        cmd = [sys.executable, "-m", "matfarm.cli", "runner", "--max-jobs", str(args.max_jobs)]
        if args.workers:
            cmd += ["--workers", str(args.workers)]
        # Ends with the service (SIGTERM: it stops without ending its jobs), even a SIGKILLed one.
        runner = subprocess.Popen(cmd, preexec_fn=tie_to_parent(signal.SIGTERM))
    app = create_app(store, ApiSettings(models_dir=env.models_dir, auth_failures=env.auth_failures,
                                        auth_window_s=env.auth_window_s))
    sys.stderr.write(f"matfarm serve: http://{args.host}:{args.port}/ (API under /v1,"
                     " docs at /docs)\n")
    # a hangup stops the service like SIGTERM (uvicorn's graceful stop, then the local Redis
    # and the runner go with it), also where SIGHUP was inherited ignored (nohup)
    signal.signal(signal.SIGHUP, lambda *_: os.kill(os.getpid(), signal.SIGTERM))
    try:
        uvicorn.run(app, host=args.host, port=args.port, log_level="warning")
    finally:
        if runner is not None:
            runner.send_signal(signal.SIGTERM)
            try:
                runner.wait(timeout=60)
            except subprocess.TimeoutExpired:
                runner.kill()
    return 0

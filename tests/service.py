# SPDX-License-Identifier: GPL-3.0-or-later
"""The job service as tests use it: a real redis-server, the API and a runner as processes.

``service`` (session-scoped) starts ``redis-server`` on a free port (AOF on), ``matfarm serve
--no-runner`` and ``matfarm runner`` with their own data folder, and gives tests a small
client: tokens, submit, wait, and the faults (kill the runner, restart Redis).
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_port(port: int, proc: subprocess.Popen, timeout: float = 60.0) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        if proc.poll() is not None:
            raise RuntimeError(f"{proc.args[0]} exited with {proc.returncode}")
        time.sleep(0.1)
    raise TimeoutError(f"nothing listens on {port}")


class Service:
    """A running service and a client for it."""

    def __init__(self, root: Path, env: dict[str, str] | None = None, workers: int = 1) -> None:
        """Start the processes; ``env`` adds to (or overrides) their environment; the runner
        has ``workers`` render workers."""
        self.root, self.workers = root, workers
        self.redis_port, self.api_port = _free_port(), _free_port()
        self.url = f"http://127.0.0.1:{self.api_port}"
        self.env = {**os.environ, "MATFARM_REDIS_URL": f"redis://127.0.0.1:{self.redis_port}/0",
                    "MATFARM_DATA_DIR": str(root / "data"),
                    "MATFARM_RECLAIM_MS": "3000",
                    "PYTHONUNBUFFERED": "1", **(env or {})}
        self.redis = self.api = self.runner = None
        self.start_redis()
        self.api = self._spawn(["serve", "--no-runner", "--port", str(self.api_port)], "api")
        _wait_port(self.api_port, self.api)
        self.start_runner()
        from matfarm.jobs.store import JobStore, connect_redis

        self.store = JobStore(connect_redis(self.env["MATFARM_REDIS_URL"]),
                              root / "data" / "artifacts")

    def _spawn(self, args: list[str], name: str) -> subprocess.Popen:
        log = open(self.root / f"{name}.log", "ab")  # noqa: SIM115 - lives with the process
        return subprocess.Popen([sys.executable, "-m", "matfarm.cli", *args], env=self.env,
                                stdout=log, stderr=log, start_new_session=True, cwd=ROOT)

    def start_redis(self) -> None:
        (self.root / "redis").mkdir(exist_ok=True)
        self.redis = subprocess.Popen(
            ["redis-server", "--port", str(self.redis_port), "--bind", "127.0.0.1",
             "--dir", str(self.root / "redis"), "--appendonly", "yes", "--appendfsync",
             "always", "--save", ""], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _wait_port(self.redis_port, self.redis)

    def restart_redis(self, down_s: float = 2.0) -> None:
        """Stop Redis (as a restart does), wait, start it again on the same files."""
        self.redis.terminate()
        self.redis.wait(timeout=30)
        time.sleep(down_s)
        self.start_redis()

    def start_runner(self, max_jobs: int = 2) -> None:
        self.runner = self._spawn(["runner", "--workers", str(self.workers), "--max-jobs",
                                   str(max_jobs)], "runner")

    def kill_runner(self) -> None:
        """SIGKILL the runner and everything it started (its Ray, its Blender workers)."""
        os.killpg(self.runner.pid, signal.SIGKILL)
        self.runner.wait(timeout=30)

    def token(self, role: str = "user", name: str = "alice") -> str:
        return self.store.create_token(name, role)

    def request(self, method: str, path: str, token: str | None, **kw):
        import httpx

        headers = dict(kw.pop("headers", {}))
        if token:
            headers["Authorization"] = f"Bearer {token}"
        return httpx.request(method, self.url + path, headers=headers, timeout=60, **kw)

    def submit(self, token: str, image: Path, spec: dict, **kw) -> str:
        import json

        resp = self.request("POST", "/v1/jobs", token, files={"image": image.read_bytes()},
                            data={"spec": json.dumps(spec)}, **kw)
        assert resp.status_code in (200, 201), resp.text
        return resp.json()["id"]

    def job(self, token: str, job_id: str) -> dict:
        resp = self.request("GET", f"/v1/jobs/{job_id}", token)
        assert resp.status_code == 200, resp.text
        return resp.json()

    def wait(self, token: str, job_id: str, timeout: float = 300,
             states: tuple[str, ...] = ("done", "failed", "cancelled")) -> dict:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            job = self.job(token, job_id)
            if job["state"] in states:
                return job
            time.sleep(0.5)
        raise TimeoutError(f"job {job_id} still {job['state']}: {self.logs()}")

    def logs(self) -> str:
        return "\n".join(f"--- {p.name}\n{p.read_text(errors='replace')[-3000:]}"
                         for p in sorted(self.root.glob("*.log")))

    def close(self) -> None:
        for proc in (self.runner, self.api):
            if proc is not None and proc.poll() is None:
                # the process alone, as an operator stops it: a SIGTERM to its whole group
                # also stops its Ray node first, and Ray's shutdown then waits ~9 s for it
                proc.send_signal(signal.SIGTERM)
                try:
                    proc.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait(timeout=30)
            if proc is not None:
                with contextlib.suppress(ProcessLookupError):  # anything left in its group
                    os.killpg(proc.pid, signal.SIGKILL)
        if self.redis is not None:
            self.redis.terminate()
            self.redis.wait(timeout=30)


@pytest.fixture(scope="session")
def service(tmp_path_factory, library_cache):
    import shutil

    if shutil.which("redis-server") is None:
        pytest.skip("redis-server is not installed (scripts/setup.sh --test installs it)")
    # the session's library cache: the service renders and describes the library once
    svc = Service(tmp_path_factory.mktemp("service"),
                  env={"MATFARM_CACHE_DIR": str(library_cache)})
    yield svc
    svc.close()

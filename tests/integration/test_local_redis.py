# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm serve``'s own Redis (no ``MATFARM_REDIS_URL``), with real ``matfarm serve``
processes and real ``redis-server``: it ends with the service however the service ends (checked
from /proc), a SIGKILLed service's job is resumed by the next service on the same data folder
with nothing lost, services on different data folders never meet, a second service on a live
data folder refuses to start, and a stale Redis left by a dead owner is stopped at start (only
when it is ours)."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.service import ROOT, _free_port

EXAMPLE = ROOT / "examples" / "images" / "brick_variant.jpg"
TINY = {"n": 2, "k": 1, "mcmc_iters": 2, "preset": "test", "seed": 7, "colour_fit": False}

pytestmark = pytest.mark.skipif(shutil.which("redis-server") is None,
                                reason="redis-server is not installed (scripts/setup.sh --test)")


def _state(pid: int) -> str | None:
    """The process state letter from /proc, ``None`` when there is no such process."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(") ", 1)[1].split()[0]
    except (OSError, IndexError):
        return None


def _running(pid: int) -> bool:
    """A zombie has ended (its files and sockets are closed); only its reaper is missing."""
    return _state(pid) not in (None, "Z", "X")


def _wait_gone(pid: int, timeout: float) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if not _running(pid):
            return True
        time.sleep(0.05)
    return False


def _children(pid: int) -> list[int]:
    out = []
    for task in Path(f"/proc/{pid}/task").iterdir():
        out += [int(c) for c in (task / "children").read_text().split()]
    return out


def _tcp_listening(pid: int) -> list[str]:
    """The TCP sockets that ``pid`` listens on (from /proc/net/tcp{,6} and its fds)."""
    inodes = set()
    for fd in Path(f"/proc/{pid}/fd").iterdir():
        target = os.readlink(fd)
        if target.startswith("socket:["):
            inodes.add(target[8:-1])
    out = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        for line in Path(table).read_text().splitlines()[1:]:
            fields = line.split()
            if fields[3] == "0A" and fields[9] in inodes:
                out.append(fields[1])
    return out


class Serve:
    """One ``matfarm serve`` process on its own data folder, no ``MATFARM_REDIS_URL``."""

    def __init__(self, data: Path, *args: str, cache: Path, log: Path | None = None) -> None:
        self.data, self.port = data, _free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.env = {k: v for k, v in os.environ.items() if k != "MATFARM_REDIS_URL"}
        # the session's library cache, never the user's ~/.cache/matfarm
        self.env.update(MATFARM_DATA_DIR=str(data), MATFARM_RECLAIM_MS="3000",
                        MATFARM_CACHE_DIR=str(cache), PYTHONUNBUFFERED="1")
        self.log = log or data.parent / f"serve-{data.name}-{self.port}.log"
        self.probe = "/healthz" if "--no-runner" in args else "/readyz"  # readyz: a runner
        with open(self.log, "ab") as out:
            self.proc = subprocess.Popen(
                [sys.executable, "-m", "matfarm.cli", "serve", "--port", str(self.port), *args],
                env=self.env, stdout=out, stderr=out, start_new_session=True, cwd=ROOT)

    def ready(self, timeout: float = 120) -> Serve:
        import httpx

        end = time.monotonic() + timeout
        while time.monotonic() < end:
            assert self.proc.poll() is None, self.logs()
            try:
                if httpx.get(self.url + self.probe, timeout=5).status_code == 200:
                    return self
            except httpx.HTTPError:
                pass
            time.sleep(0.2)
        raise TimeoutError(self.logs())

    def pidfile(self) -> dict:
        return json.loads((self.data / "redis" / "matfarm.pid").read_text())

    @property
    def redis_pid(self) -> int:
        return self.pidfile()["redis"]

    def store(self):
        """A store on this service's Redis, in this process (a client like the CLI)."""
        from matfarm.api.localredis import url_for
        from matfarm.jobs.store import JobStore, connect_redis

        return JobStore(connect_redis(url_for(self.data / "redis")), self.data / "artifacts")

    def cli(self, *args: str, env: dict | None = None) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "matfarm.cli", *args], capture_output=True,
                              text=True, env={**self.env, **(env or {})}, timeout=120, cwd=ROOT)

    def token(self, name: str) -> str:
        made = self.cli("token", "create", "--name", name)
        assert made.returncode == 0, made.stderr
        return made.stdout.strip()

    def request(self, method: str, path: str, token: str, **kw):
        import httpx

        return httpx.request(method, self.url + path, timeout=60,
                             headers={"Authorization": f"Bearer {token}"}, **kw)

    def submit(self, token: str, spec: dict) -> str:
        resp = self.request("POST", "/v1/jobs", token, files={"image": EXAMPLE.read_bytes()},
                            data={"spec": json.dumps(spec)})
        assert resp.status_code == 201, resp.text
        return resp.json()["id"]

    def job(self, token: str, job_id: str) -> dict:
        resp = self.request("GET", f"/v1/jobs/{job_id}", token)
        assert resp.status_code == 200, resp.text
        return resp.json()

    def logs(self) -> str:
        redis_log = self.data / "redis" / "redis.log"
        return "\n".join(f"--- {p}\n{p.read_text(errors='replace')[-3000:]}"
                         for p in (self.log, redis_log) if p.exists())

    def close(self) -> None:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)  # the service alone: it stops its runner
            try:
                self.proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(timeout=30)
        with contextlib.suppress(ProcessLookupError):  # what a failed test left in its group
            os.killpg(self.proc.pid, signal.SIGKILL)
        pidfile = self.data / "redis" / "matfarm.pid"
        info = json.loads(pidfile.read_text() or "{}") if pidfile.exists() else {}
        if "redis" in info and _running(info["redis"]):  # only after a failed test
            os.kill(info["redis"], signal.SIGKILL)


@pytest.fixture
def serve(library_cache):
    started: list[Serve] = []

    def start(data: Path, *args: str) -> Serve:
        started.append(Serve(data, *args, cache=library_cache))
        return started[-1]

    yield start
    for svc in started:
        svc.close()


@pytest.mark.blender
@pytest.mark.ray
def test_a_sigkilled_service_takes_its_redis_along_and_the_next_resumes_the_job(serve,
                                                                                tmp_path):
    data = tmp_path / "data"
    first = serve(data, "--workers", "1", "--max-jobs", "1").ready()
    token = first.token("ivy")
    job_id = first.submit(token, TINY)
    end = time.monotonic() + 400
    while time.monotonic() < end:  # kill it once a render is kept
        job = first.job(token, job_id)
        if job["progress"].get("valid", 0) >= 1 or job["state"] not in ("queued", "running"):
            break
        time.sleep(0.2)
    assert job["state"] == "running", (job, first.logs())
    before = first.store().events(job_id, count=10000)  # (the SSE route follows the job)
    redis_pid = first.redis_pid
    runners = [c for c in _children(first.proc.pid)
               if "matfarm.cli runner" in Path(f"/proc/{c}/cmdline").read_bytes()
               .replace(b"\0", b" ").decode()]
    assert len(runners) == 1 and _running(redis_pid)

    first.proc.send_signal(signal.SIGKILL)  # the service alone, not its process group
    first.proc.wait(timeout=30)
    assert _wait_gone(redis_pid, 5), f"redis-server {redis_pid} outlived its service"
    assert not (data / "redis" / "redis.sock").exists()
    assert _wait_gone(runners[0], 30), "the runner outlived its service by 30 s"

    second = serve(data, "--workers", "1", "--max-jobs", "1").ready()
    assert second.redis_pid != redis_pid
    end = time.monotonic() + 600
    while time.monotonic() < end:
        job = second.job(token, job_id)  # the token came back from the AOF too
        if job["state"] in ("done", "failed", "cancelled"):
            break
        time.sleep(0.5)
    assert job["state"] == "done" and job["attempts"] == 2, (job, second.logs())
    after = second.store().events(job_id, count=10000)
    assert after[:len(before)] == before  # every event written before the kill is there
    resumed = [data for _, stage, data in after[len(before):] if stage == "resume"]
    assert len(resumed) == 1 and resumed[0]["renders_kept"] >= 1


def test_services_on_two_data_folders_never_meet_and_a_second_on_one_refuses(serve, tmp_path):
    a = serve(tmp_path / "a", "--no-runner")
    b = serve(tmp_path / "b", "--no-runner")
    a.ready(), b.ready()
    ta, tb = a.token("ann"), b.store().create_token("bob", "user")
    ja, jb = a.submit(ta, TINY), b.submit(tb, TINY)  # no runner: they just queue
    assert [j["id"] for j in a.request("GET", "/v1/jobs", ta).json()["jobs"]] == [ja]
    assert [j["id"] for j in b.request("GET", "/v1/jobs", tb).json()["jobs"]] == [jb]
    assert a.request("GET", "/v1/me", tb).status_code == 401
    assert b.request("GET", f"/v1/jobs/{ja}", ta).status_code == 401
    ra, rb = a.redis_pid, b.redis_pid
    assert ra != rb
    for svc, pid in ((a, ra), (b, rb)):
        assert os.readlink(f"/proc/{pid}/cwd") == str(svc.data / "redis")
        assert _tcp_listening(pid) == []  # the Unix socket only
        assert svc.pidfile()["owner"] == svc.proc.pid

    again = serve(tmp_path / "a", "--no-runner")
    assert again.proc.wait(timeout=120) == 2
    err = again.log.read_text()
    assert "is in use" in err and f"matfarm process {a.proc.pid} (matfarm serve)" in err, err
    assert "MATFARM_REDIS_URL" in err
    assert a.redis_pid == ra and _running(ra)
    assert a.request("GET", "/v1/me", ta).status_code == 200

    # Sharing one Redis on purpose: a unix:// MATFARM_REDIS_URL, from any data folder.
    shared = a.cli("token", "create", "--name", "cat", env={
        "MATFARM_REDIS_URL": f"unix://{a.data}/redis/redis.sock?db=0",
        "MATFARM_DATA_DIR": str(tmp_path / "c")})
    assert shared.returncode == 0, shared.stderr
    assert a.request("GET", "/v1/me", shared.stdout.strip()).json()["owner"] == "cat"
    assert not (tmp_path / "c" / "redis").exists()


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_the_local_redis_ends_with_the_service(serve, tmp_path, sig):
    svc = serve(tmp_path / "data", "--no-runner").ready()
    pid = svc.redis_pid
    svc.proc.send_signal(sig)
    svc.proc.wait(timeout=60)
    assert _wait_gone(pid, 5), f"redis-server {pid} outlived its service ({sig!r})"
    assert not (svc.data / "redis" / "redis.sock").exists()


def _dead_pid() -> int:
    proc = subprocess.Popen(["true"])
    proc.wait()
    return proc.pid


def test_a_stale_redis_of_ours_is_stopped_at_start_and_its_data_kept(serve, tmp_path):
    from matfarm.api.localredis import redis_command, url_for
    from matfarm.jobs.store import JobStore, connect_redis

    folder = tmp_path / "data" / "redis"
    folder.mkdir(parents=True)
    # As a service without a parent-death signal would have left it: running, owner dead.
    stale = subprocess.Popen(redis_command(shutil.which("redis-server"), folder),
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    store = None
    for _ in range(100):
        try:
            store = JobStore(connect_redis(url_for(folder)), tmp_path / "data" / "artifacts")
            break
        except Exception:
            time.sleep(0.1)
    assert store is not None
    token = store.create_token("old", "user")
    (folder / "matfarm.pid").write_text(json.dumps(
        {"owner": _dead_pid(), "command": "matfarm serve", "redis": stale.pid}))

    svc = serve(tmp_path / "data", "--no-runner").ready()
    assert stale.wait(timeout=60) == 0  # SIGTERM: it synced its AOF and left
    assert svc.redis_pid != stale.pid and _running(svc.redis_pid)
    assert svc.request("GET", "/v1/me", token).json()["owner"] == "old"
    assert "stopping the stale local redis-server" in svc.log.read_text()


def test_a_pid_file_naming_a_process_not_ours_leaves_it_alone(tmp_path):
    folder = tmp_path / "data" / "redis"
    folder.mkdir(parents=True)
    other = subprocess.Popen(["sleep", "120"])
    try:
        (folder / "matfarm.pid").write_text(json.dumps({"owner": _dead_pid(), "redis": other.pid}))
        env = {k: v for k, v in os.environ.items() if k != "MATFARM_REDIS_URL"}
        env["MATFARM_DATA_DIR"] = str(tmp_path / "data")
        cmd = [sys.executable, "-m", "matfarm.cli", "token", "create", "--name", "dan"]
        made = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=120)
        assert made.returncode == 0 and made.stdout.startswith("mf_"), made.stderr
        assert other.poll() is None  # a sleep with a reused pid is not our Redis

        # Something we did not start on the socket: refused, never adopted.
        with socket.socket(socket.AF_UNIX) as listener:
            listener.bind(str(folder / "redis.sock"))
            listener.listen()
            refused = subprocess.run(cmd, capture_output=True, text=True, env=env,
                                     timeout=120)
        assert refused.returncode == 2
        assert "did not start listens on" in refused.stderr and "redis.sock" in refused.stderr
    finally:
        other.kill()
        other.wait()

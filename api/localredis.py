# SPDX-License-Identifier: GPL-3.0-or-later
"""The Redis a matfarm process starts for itself when no ``MATFARM_REDIS_URL`` is set.

It lives in ``MATFARM_DATA_DIR/redis``: it listens only on the Unix socket ``redis.sock``
there (``port 0``: no TCP), so services with different data folders can never meet. Its
owner holds an exclusive ``flock`` on ``matfarm.pid`` (which names the owner and the Redis) for
as long as it runs; the kernel drops the lock however the owner ends. The Redis gets a
parent-death signal (``PR_SET_PDEATHSIG``, SIGTERM), so it ends with its owner even when the
owner is SIGKILLed. At start, a Redis that the pid file names and that is still running
(checked to be ours: ``redis-server``, its working folder and its socket) is stopped first.

``matfarm serve`` must own its data folder (:func:`local_redis` with ``own=True``) and refuses to
start while another process owns it. The tools (``matfarm runner``, ``matfarm token``) join
the owner's Redis when there is one, and otherwise start their own for as long as they run.
"""

from __future__ import annotations

import contextlib
import ctypes
import fcntl
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.parse
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from matfarm.errors import ConfigError

SOCKET = "redis.sock"
PIDFILE = "matfarm.pid"
LOGFILE = "redis.log"
PR_SET_PDEATHSIG = 1
SUN_PATH_MAX = 107
"""Longest Unix socket path Linux takes (``sun_path`` is 108 bytes with its NUL)."""
START_S = 60.0
STOP_S = 30.0


def socket_path(folder: Path) -> Path:
    """The Unix socket of the local Redis in ``folder``."""
    return folder / SOCKET


def url_for(folder: Path) -> str:
    """The ``unix://`` URL of the local Redis in ``folder``."""
    return "unix://" + urllib.parse.quote(str(socket_path(folder).absolute())) + "?db=0"


def tie_to_parent(sig: int = signal.SIGTERM) -> Callable[[], None]:
    """A ``preexec_fn`` that has the kernel send ``sig`` to the child when the thread that
    started it ends (call ``Popen`` from the main thread, which lives as long as the process)."""
    prctl = ctypes.CDLL(None, use_errno=True).prctl
    parent = os.getpid()

    def child() -> None:
        if prctl(PR_SET_PDEATHSIG, sig, 0, 0, 0) != 0:
            os._exit(126)
        if os.getppid() != parent:  # the parent died before the signal was armed
            os._exit(1)

    return child


def _proc(pid: int, name: str) -> str | None:
    try:
        if name == "cwd":
            return os.readlink(f"/proc/{pid}/cwd")
        return Path(f"/proc/{pid}/{name}").read_bytes().replace(b"\0", b" ").decode(
            errors="replace").strip()
    except OSError:
        return None


def alive(pid: int) -> bool:
    """Whether ``pid`` runs (a zombie, which holds no files or sockets, does not)."""
    stat = _proc(pid, "stat")
    return stat is not None and stat.rsplit(")", 1)[-1].split()[0] not in ("Z", "X")


def is_our_redis(pid: int, folder: Path) -> bool:
    """Whether ``pid`` is a live ``redis-server`` serving ``folder``'s socket from ``folder``."""
    cwd, cmdline = _proc(pid, "cwd"), _proc(pid, "cmdline") or ""
    return (alive(pid) and _proc(pid, "comm") == "redis-server" and cwd is not None
            and Path(cwd) == folder.resolve()
            and any(str(socket_path(f)) in cmdline for f in (folder.absolute(), folder.resolve())))


def _answers(path: Path) -> bool:
    with socket.socket(socket.AF_UNIX) as s:
        s.settimeout(1.0)
        try:
            s.connect(str(path))
        except OSError:
            return False
        return True


def _read(fd: int) -> dict[str, Any]:
    os.lseek(fd, 0, os.SEEK_SET)
    raw = os.read(fd, 65536)
    try:
        info = json.loads(raw) if raw.strip() else {}
    except ValueError:
        return {}
    return info if isinstance(info, dict) else {}


def _write(fd: int, info: dict[str, Any]) -> None:
    os.ftruncate(fd, 0)
    os.pwrite(fd, json.dumps(info).encode() + b"\n", 0)
    os.fsync(fd)


def _stop(pid: int) -> None:
    """SIGTERM (Redis syncs its AOF and leaves), SIGKILL if it is still there after STOP_S."""
    for sig, wait in ((signal.SIGTERM, STOP_S), (signal.SIGKILL, 10.0)):
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, sig)
        end = time.monotonic() + wait
        while time.monotonic() < end:
            if not alive(pid):
                return
            time.sleep(0.05)
    raise ConfigError(f"a stale redis-server (pid {pid}) did not stop")


def _in_use(folder: Path, pidfile: Path) -> ConfigError:
    info: dict[str, Any] = {}
    for _ in range(20):  # the owner may be writing it just now
        with contextlib.suppress(OSError):
            fd = os.open(pidfile, os.O_RDONLY)
            try:
                info = _read(fd)
            finally:
                os.close(fd)
        if info.get("owner"):
            break
        time.sleep(0.05)
    who = (f"matfarm process {info['owner']} ({info.get('command', '?')})"
           if info.get("owner") else "another matfarm process")
    return ConfigError(
        f"the data folder {folder.parent} is in use: its local Redis ({url_for(folder)}) belongs"
        f" to {who}, which is still running. Stop that one first or use another"
        " MATFARM_DATA_DIR; to share one Redis on purpose, set MATFARM_REDIS_URL")


def _clear_stale(folder: Path, previous: dict[str, Any]) -> None:
    pid = previous.get("redis")
    if isinstance(pid, int) and is_our_redis(pid, folder):
        sys.stderr.write(f"matfarm: stopping the stale local redis-server (pid {pid}) that a"
                         f" matfarm process (pid {previous.get('owner')}) left running\n")
        _stop(pid)
    sock = socket_path(folder)
    if os.path.lexists(sock):
        if _answers(sock):
            raise ConfigError(f"something this data folder's service did not start listens on"
                              f" {sock}; stop it (or remove the socket) first")
        sock.unlink()


def redis_command(binary: str, folder: Path) -> list[str]:
    """The ``redis-server`` command line of ``folder``'s Redis: AOF on, every write synced,
    the Unix socket only."""
    return [binary, "--port", "0", "--unixsocket", str(socket_path(folder)),
            "--unixsocketperm", "700", "--dir", str(folder), "--appendonly", "yes",
            "--appendfsync", "always", "--save", "", "--daemonize", "no",
            "--logfile", str(folder / LOGFILE)]


def _spawn(binary: str, folder: Path) -> subprocess.Popen:
    if threading.current_thread() is not threading.main_thread():
        raise RuntimeError("the local Redis must be started from the main thread (its"
                           " parent-death signal follows the thread that forks it)")
    # Its own session: a terminal's Ctrl-C reaches the service, which stops it last.
    return subprocess.Popen(redis_command(binary, folder), stdin=subprocess.DEVNULL,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True,
                            preexec_fn=tie_to_parent(signal.SIGTERM))


def _wait_ready(proc: subprocess.Popen, folder: Path) -> None:
    import redis

    client = redis.Redis(unix_socket_path=str(socket_path(folder)), socket_timeout=5)
    end = time.monotonic() + START_S
    try:
        while time.monotonic() < end and proc.poll() is None:
            try:
                if client.ping():
                    return
            except (redis.ConnectionError, redis.TimeoutError, redis.BusyLoadingError):
                time.sleep(0.05)
    finally:
        client.close()
    log = folder / LOGFILE
    tail = log.read_text(errors="replace")[-1500:] if log.exists() else ""
    state = "exited" if proc.poll() is not None else f"did not answer in {START_S:.0f} s"
    raise ConfigError(f"the local redis-server {state} (log {log}):\n{tail}")


@contextlib.contextmanager
def local_redis(folder: Path, own: bool, command: str = "matfarm") -> Iterator[str]:
    """The URL of ``folder``'s Redis while the block runs: started (and stopped after) when no
    live process owns ``folder``, the owner's otherwise, or a :class:`ConfigError` with
    ``own`` (``matfarm serve``: a service never shares another's data folder)."""
    folder = folder.absolute()
    folder.mkdir(parents=True, exist_ok=True)
    sock = socket_path(folder)
    if len(os.fsencode(sock)) > SUN_PATH_MAX:
        raise ConfigError(f"the local Redis socket path {sock} is longer than {SUN_PATH_MAX}"
                          " bytes (a Unix socket limit): use a shorter MATFARM_DATA_DIR, or"
                          " set MATFARM_REDIS_URL")
    pidfile = folder / PIDFILE
    fd = os.open(pidfile, os.O_RDWR | os.O_CREAT, 0o600)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            owner = True
        except BlockingIOError:
            owner = False
        if not owner:
            if own:
                raise _in_use(folder, pidfile)
            yield url_for(folder)  # the owner's, which ends with the owner
            return
        binary = shutil.which("redis-server")
        if binary is None:
            raise ConfigError("redis-server is not installed (apt-get install redis-server),"
                              " and MATFARM_REDIS_URL is not set")
        _clear_stale(folder, _read(fd))
        _write(fd, {"owner": os.getpid(), "command": command})
        proc = _spawn(binary, folder)
        try:
            _write(fd, {"owner": os.getpid(), "command": command, "redis": proc.pid,
                        "socket": str(sock)})
            _wait_ready(proc, folder)
            yield url_for(folder)
        finally:
            proc.terminate()
            try:
                proc.wait(timeout=STOP_S)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=10)
            _write(fd, {})
    finally:
        os.close(fd)  # drops the lock

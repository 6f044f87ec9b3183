# SPDX-License-Identifier: GPL-3.0-or-later
"""Run a Blender render worker as a child process, with limits enforced from outside.

The supervisor holds no bpy. It starts ``matfarm.workers.child``, sends it typed requests over a
private pipe, and while it waits it watches the clock and the child's resident memory: past the
request's ``timeout_s`` or ``memory_mb`` the child is killed and the request is reported as
``timeout`` or ``crash``; a child that dies on its own (a native crash, ``os._exit``) is a
``crash`` with the signal or exit code. A fresh child is started for the next request. Children
are also recycled after ``max_renders`` requests or when their memory grows past
``recycle_rss_mb``.

Every child runs in the OS sandbox of ``workers/isolation.py`` (``isolation``: strict, basic,
off), set up once when the child starts.
"""

from __future__ import annotations

import logging
import os
import select
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import msgspec

from matfarm.errors import WorkerError
from matfarm.settings import child_environment
from matfarm.workers import isolation as iso
from matfarm.workers import protocol
from matfarm.workers.protocol import RenderRequest, RenderResult
from matfarm.workers.settings import RenderSettings

log = logging.getLogger(__name__)
POLL_S = 0.02


@dataclass(frozen=True)
class WorkerSettings:
    """How a supervised render worker runs."""

    render: RenderSettings = RenderSettings()
    """Settings the child builds its studio with (requests may override them)."""
    max_renders: int = 500
    """Recycle the child after this many requests."""
    recycle_rss_mb: float = 1536.0
    """Recycle the child after a request that leaves it above this resident memory."""
    address_space_mb: int = 8192
    """Hard RLIMIT_AS of a CPU child, so a runaway allocation fails inside the program as a
    MemoryError (0: none). Not applied to GPU or EEVEE children: drivers reserve huge address
    ranges. The supervisor's resident-memory watch applies to every child."""
    startup_timeout_s: float = 120.0
    """How long a new child may take to import bpy and build the studio."""
    group_library: str | None = None
    """Folder of the node-group library (``index.json`` + ``.blend`` files), if any."""
    max_nodes: int = 256
    """Node-count cap per program."""
    python: str = sys.executable
    """Interpreter that runs the child (it must have bpy)."""
    isolation: str = "auto"
    """OS sandbox of the child: ``strict``, ``basic``, ``off`` or ``auto`` (strict where the
    kernel allows it, else basic); see ``workers/isolation.py``."""
    file_size_mb: int = 1024
    """RLIMIT_FSIZE of an isolated child: no file it writes grows past this (a file-size
    bomb fails with EFBIG)."""
    open_files: int = 1024
    """RLIMIT_NOFILE of an isolated child."""
    processes: int = 512
    """RLIMIT_NPROC of a strict child (threads count; counted inside its user namespace)."""

    @classmethod
    def from_settings(cls, env: Any, render: RenderSettings | None = None) -> WorkerSettings:
        """Worker settings from matfarm's ``Settings`` (the ``MATFARM_*`` environment): node
        groups, interpreter, node cap and the recycling limits, with ``render`` for the studio."""
        return cls(render=render or RenderSettings(), group_library=env.node_groups,
                   python=env.worker_python, max_nodes=env.max_nodes,
                   max_renders=env.max_renders, recycle_rss_mb=env.recycle_rss_mb,
                   isolation=env.isolation)


def _cpu_cycles(render: RenderSettings) -> bool:
    return render.device == "cpu" and render.engine == "cycles"


def pool_cpus(render: RenderSettings) -> int:
    """CPUs a child rendering with ``render`` should size Blender's task pool for
    (``workers/child.py``): the render threads of a CPU Cycles render that uses fewer than
    every CPU this process may use, else 0 (all of them)."""
    threads = render.threads if _cpu_cycles(render) else 0
    return threads if 0 < threads < len(os.sched_getaffinity(0)) else 0


class Supervisor:
    """One supervised Blender child; ``render`` is the whole interface."""

    def __init__(self, settings: WorkerSettings | None = None) -> None:
        self.settings = settings or WorkerSettings()
        self._tmp = tempfile.TemporaryDirectory(prefix="matfarm-worker-")
        self.workdir = Path(self._tmp.name)
        self.proc: subprocess.Popen | None = None
        self._tx: Any = None
        self._aborted = False
        self._rx: Any = None
        self.served_by_child = 0
        self.starts = 0
        self.last_ready: protocol.Ready | None = None
        self.pool_cpus = pool_cpus(self.settings.render)
        """CPUs the current (or next) child's task pool is sized for (0: all it may use)."""
        self.isolation = iso.resolve(self.settings.isolation)
        """The isolation this supervisor's children run with: strict, basic or off."""
        self.child_pid: int | None = None
        """Process id (in this PID namespace) of the Python process in the current child."""

    # -- lifecycle ---------------------------------------------------------------------------
    def start(self) -> protocol.Ready:
        """Start a child (if none is alive) and wait until its studio is built."""
        if self.alive():
            return self.last_ready
        self._reap()
        req_r, req_w = os.pipe()
        res_r, res_w = os.pipe()
        s = self.settings
        cpu_only = _cpu_cycles(s.render)
        cmd = [s.python, "-m", "matfarm.workers.child", "--in-fd", str(req_r),
               "--out-fd", str(res_w), "--workdir", str(self.workdir),
               "--settings", msgspec.json.encode(s.render).decode(),
               "--max-nodes", str(s.max_nodes),
               "--address-space-mb", str(s.address_space_mb if cpu_only else 0),
               "--pool-cpus", str(self.pool_cpus)]
        if s.group_library:
            cmd += ["--groups", str(s.group_library)]
        env, fds = None, [req_r, res_w]
        if self.isolation != "off":
            cmd += ["--file-size-mb", str(s.file_size_mb), "--open-files", str(s.open_files)]
            for sub in ("home", "tmp"):
                (self.workdir / sub).mkdir(exist_ok=True)
            env = child_environment(self.workdir)
        if self.isolation == "strict":
            cmd = self._jail(fds) + cmd + ["--processes", str(s.processes)]
        log_path = self.workdir / "child.log"
        try:
            with open(log_path, "wb") as log_fh:
                self.proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL,
                                             stdout=subprocess.DEVNULL, stderr=log_fh,
                                             pass_fds=fds, cwd=self.workdir, env=env,
                                             start_new_session=True)
        finally:
            for fd in fds[2:]:
                os.close(fd)
        os.close(req_r)
        os.close(res_w)
        self._tx = os.fdopen(req_w, "wb")
        self._rx = os.fdopen(res_r, "rb", buffering=0)
        self.starts += 1
        self.served_by_child = 0
        payload = self._wait(time.monotonic() + s.startup_timeout_s, memory_mb=None)
        if not isinstance(payload, bytes):
            tail = self.log_tail()
            self._kill()
            raise WorkerError(f"render worker failed to start ({payload}): {tail}")
        ready = protocol.decode(payload, protocol.Ready)
        self.child_pid = self.proc.pid
        if self.isolation == "strict":  # the child's own pid is one of its PID namespace
            self.child_pid = _sandboxed_pid(self.proc.pid) or self.proc.pid
            ready = msgspec.structs.replace(ready, pid=self.child_pid)
        self.last_ready = ready
        log.info("render worker %s ready in %.2fs (Blender %s)", self.last_ready.pid,
                 self.last_ready.startup_s, self.last_ready.blender)
        return self.last_ready

    def alive(self) -> bool:
        """Whether a child is running."""
        return self.proc is not None and self.proc.poll() is None

    @property
    def pid(self) -> int | None:
        """Process id of the current child (its Python process, also when sandboxed)."""
        return self.child_pid if self.alive() else None

    def _jail(self, fds: list[int]) -> list[str]:
        """The bubblewrap command line for a strict child; the seccomp program's pipe is
        appended to ``fds``."""
        s = self.settings
        jail = iso.Jail(workdir=self.workdir, gpu=s.render.device != "cpu",
                        read_only=iso.read_only_paths(s.python, [s.group_library]))
        sec_r, sec_w = os.pipe()
        try:
            os.write(sec_w, iso.seccomp_program())
        finally:
            os.close(sec_w)
        fds.append(sec_r)
        return iso.bwrap_command(jail, sec_r)

    def close(self) -> None:
        """Stop the child (politely, then by force) and remove the working directory."""
        self.recycle()
        self._tmp.cleanup()

    def __enter__(self) -> Supervisor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def recycle(self) -> None:
        """Replace the child with a fresh one at the next request."""
        if self.alive():
            try:
                protocol.write_frame(self._tx, protocol.Shutdown())
                self.proc.wait(timeout=10)
            except (OSError, subprocess.TimeoutExpired):
                self._kill()
        self._reap()

    # -- requests ----------------------------------------------------------------------------
    def render(self, req: RenderRequest) -> RenderResult:
        """Serve ``req`` in the child; timeouts and crashes come back as results."""
        self._aborted = False
        if pool_cpus(req.settings) != self.pool_cpus:
            self.recycle()  # a child's task pool keeps the size it started with
            self.pool_cpus = pool_cpus(req.settings)
        try:
            self.start()
        except WorkerError as err:  # aborted while starting, or Blender would not start
            return self._lost(req, "crash", str(err))
        started = time.monotonic()
        try:
            protocol.write_frame(self._tx, req)
        except OSError:
            return self._lost(req, "crash", "the render worker died before the request")
        lim = req.settings
        payload = self._wait(started + lim.timeout_s, memory_mb=lim.memory_mb)
        if isinstance(payload, bytes):
            result = protocol.decode(payload, RenderResult)
            result = msgspec.structs.replace(result, worker_pid=self.child_pid or
                                             result.worker_pid, isolation=self.isolation)
            self.served_by_child += 1
            if (self.served_by_child >= self.settings.max_renders
                    or result.rss_mb > self.settings.recycle_rss_mb):
                log.info("recycling render worker after %d requests (%.0f MiB)",
                         self.served_by_child, result.rss_mb)
                self.recycle()
            return result
        kind, reason = payload
        return self._lost(req, kind, reason)

    def abort(self) -> bool:
        """Kill the child's current request from another thread (its render returns
        ``cancelled``); False when no child runs."""
        proc = self.proc
        if proc is None or proc.poll() is not None:
            return False
        self._aborted = True
        self._signal_all()
        return True

    def _lost(self, req: RenderRequest, kind: str, reason: str) -> RenderResult:
        if self._aborted:
            kind, reason = "cancelled", "the request was cancelled and its render stopped"
        self._aborted = False
        pid = (self.child_pid or self.proc.pid) if self.proc else 0
        self._kill()
        self._reap()
        return RenderResult(request_id=req.request_id, valid=False, error_kind=kind,
                            reason=reason, worker_pid=pid, isolation=self.isolation)

    def _wait(self, deadline: float, memory_mb: int | None) -> bytes | tuple[str, str]:
        """A frame from the child, or ``(error_kind, reason)`` when it can't deliver one."""
        fd = self._rx.fileno()
        while True:
            ready, _, _ = select.select([fd], [], [], POLL_S)
            if ready:
                payload = protocol.read_frame(self._rx)
                if payload is not None:
                    return payload
                return "crash", self._death_reason()
            if self.proc.poll() is not None:
                return "crash", self._death_reason()
            if memory_mb is not None:
                rss = _rss_mb(self.child_pid or self.proc.pid)
                if rss > memory_mb:
                    return "crash", (f"the render worker exceeded its memory limit"
                                     f" ({rss:.0f} MiB > {memory_mb} MiB) and was killed")
            if time.monotonic() > deadline:
                return "timeout", "the program did not finish in time and the render worker" \
                                  " was killed"

    def _death_reason(self) -> str:
        try:
            code = self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            return "the render worker stopped answering"
        if self.isolation == "strict" and 128 < code < 128 + signal.NSIG:
            code = 128 - code  # bubblewrap exits with 128 + the signal that killed the child
        if code < 0:
            name = signal.Signals(-code).name
            return f"the render worker crashed ({name}){self._tail_note()}"
        return f"the render worker exited with code {code}{self._tail_note()}"

    def _tail_note(self) -> str:
        tail = self.log_tail(3)
        return f": {tail}" if tail else ""

    def log_tail(self, lines: int = 5) -> str:
        """The last lines the child wrote to stderr."""
        path = self.workdir / "child.log"
        try:
            text = path.read_bytes()[-4000:].decode("utf-8", "replace")
        except OSError:
            return ""
        return " | ".join(x.strip() for x in text.splitlines()[-lines:] if x.strip())

    def _signal_all(self) -> None:
        """SIGKILL the child's whole process group (a strict child's PID namespace dies with
        its bubblewrap: ``--die-with-parent``)."""
        proc = self.proc
        if proc is None:
            return
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # start_new_session: the group is the pid
        except OSError:
            pass
        if self.child_pid and self.child_pid != proc.pid:
            try:
                os.kill(self.child_pid, signal.SIGKILL)
            except OSError:
                pass

    def _kill(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self._signal_all()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                log.error("render worker %s did not die", self.proc.pid)

    def _reap(self) -> None:
        for stream in (self._tx, self._rx):
            if stream is not None:
                try:
                    stream.close()
                except OSError:
                    pass
        self._tx = self._rx = None
        if self.proc is not None and self.proc.poll() is None:
            self._kill()
        self.proc = None
        self.child_pid = None


def _sandboxed_pid(bwrap_pid: int) -> int | None:
    """The process below ``bwrap_pid`` that is not bubblewrap itself (the child's Python)."""
    parents: dict[int, int] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text().rsplit(") ", 1)[1].split()
                comm = (entry / "comm").read_text().strip()
            except (OSError, IndexError):
                continue
            if comm != "bwrap":
                parents[int(entry.name)] = int(stat[1])
            else:
                parents[-int(entry.name)] = int(stat[1])  # bubblewrap's own processes
    tree = {bwrap_pid}
    for _ in range(4):  # bwrap -> (bwrap init) -> python
        tree |= {-pid for pid, parent in parents.items() if pid < 0 and parent in tree}
    found = [pid for pid, parent in parents.items() if pid > 0 and parent in tree]
    return min(found) if found else None


def _rss_mb(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/statm", encoding="ascii") as fh:
            return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError, IndexError):
        return 0.0

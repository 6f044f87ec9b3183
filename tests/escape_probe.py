# SPDX-License-Identifier: GPL-3.0-or-later
"""A render worker child that runs escape probes, for the OS-isolation tests.

The Python policy and the bpy proxies stop a program long before it could open a socket or
read a file. To test the layer under them (``workers/isolation.py``) as if a program had found
a way past them (a memory-safety bug, a node type that reads files), the tests run the ordinary
child (``matfarm.workers.child``) through this launcher instead, exactly like
``tests/native_crash.py``. It changes one thing: a request whose source carries
:data:`MARKER` followed by a JSON object is not run as a program; the child runs the probes of
:func:`probe` with those parameters, in its own process after every isolation step has been
taken, and sends the report back as the result's ``reason`` (JSON). Nothing in matfarm is told.

:func:`launcher` writes an executable that the supervisor can use as its interpreter
(``WorkerSettings.python`` or ``MATFARM_WORKER_PYTHON``).
"""

from __future__ import annotations

import ctypes
import errno
import json
import os
import resource
import runpy
import socket
import sys
from pathlib import Path
from typing import Any

MARKER = "# matfarm-probe: "
"""A comment line ``# matfarm-probe: {json}`` that makes this launcher's child run the probes."""
PTRACE_DETACH, PTRACE_SEIZE, PTRACE_INTERRUPT = 17, 0x4206, 0x4207
WALL = 0x40000000


def launcher(folder: Path) -> Path:
    """Write ``folder/probing-python``: runs this module with the test interpreter."""
    path = folder / "probing-python"
    path.write_text(f'#!/bin/sh\nexec "{sys.executable}" "{Path(__file__).resolve()}" "$@"\n')
    path.chmod(0o755)
    return path


def _err(exc: BaseException) -> str:
    code = getattr(exc, "errno", None)
    return errno.errorcode.get(code, type(exc).__name__) if code else type(exc).__name__


def _tcp(host: str, port: int) -> str:
    try:
        with socket.create_connection((host, port), timeout=2):
            return "connected"
    except OSError as exc:
        return _err(exc)


def _udp(host: str, port: int, payload: bytes) -> str:
    try:
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
            sock.sendto(payload, (host, port))
            return "sent"
    except OSError as exc:
        return _err(exc)


def _read(path: str) -> str:
    try:
        if os.path.isdir(path):
            os.listdir(path)
        else:
            with open(path, "rb") as fh:
                fh.read(1)
        return "read"
    except OSError as exc:
        return _err(exc)


def _write(folder: str) -> str:
    target = os.path.join(folder, f"matfarm-probe-{os.getpid()}")
    try:
        with open(target, "wb") as fh:
            fh.write(b"x")
        os.remove(target)
        return "written"
    except OSError as exc:
        return _err(exc)


def _forks(count: int) -> int:
    made = 0
    for _ in range(count):
        try:
            pid = os.fork()
        except OSError:
            break
        if pid == 0:
            os._exit(0)
        os.waitpid(pid, 0)
        made += 1
    return made


def _file_size(path: str, size: int) -> str:
    block = b"\0" * 2**20
    written = 0
    try:
        with open(path, "wb") as fh:
            while written < size:
                written += fh.write(block)
                fh.flush()
        return f"wrote {written}"
    except OSError as exc:
        return _err(exc)
    finally:
        if os.path.exists(path):
            os.remove(path)


def _ptrace(pid: int) -> str:
    libc = ctypes.CDLL(None, use_errno=True)
    libc.ptrace.argtypes = [ctypes.c_long, ctypes.c_long, ctypes.c_void_p, ctypes.c_void_p]
    if libc.ptrace(PTRACE_SEIZE, pid, None, None) != 0:
        return errno.errorcode.get(ctypes.get_errno(), "failed")
    # attached: stop and release the tracee at once (the test process must go on)
    libc.ptrace(PTRACE_INTERRUPT, pid, None, None)
    os.waitpid(pid, WALL)
    libc.ptrace(PTRACE_DETACH, pid, None, None)
    return "attached"


def probe(params: dict[str, Any]) -> dict[str, Any]:
    """Try every escape ``params`` names; what happened to each."""
    env = dict(os.environ)
    secrets = params.get("secrets", {})
    with open("/proc/net/dev", encoding="ascii") as fh:
        interfaces = sorted(line.split(":")[0].strip() for line in fh.readlines()[2:])
    pids = sorted(int(p) for p in os.listdir("/proc") if p.isdigit())
    return {
        "env": sorted(env),
        "home": env.get("HOME", ""),
        "secrets_seen": sorted(name for name, value in secrets.items()
                               if name in env or any(value in v for v in env.values())),
        "interfaces": interfaces,
        "tcp": {f"{h}:{p}": _tcp(h, p) for h, p in params.get("tcp", [])},
        "udp": {f"{h}:{p}": _udp(h, p, params.get("udp_payload", "probe").encode())
                for h, p in params.get("udp", [])},
        "unix_socket": _unix(),
        "read": {p: _read(p) for p in params.get("read", [])},
        "write": {p: _write(p) for p in params.get("write", [])},
        "pids": pids,
        "supervisor_visible": os.path.exists(f"/proc/{params.get('supervisor', 0)}"),
        "forks": _forks(params.get("forks", 0)),
        "file_size": _file_size(os.path.join(os.getcwd(), "probe-bomb"),
                                params.get("file_size", 0)),
        "ptrace": _ptrace(params["supervisor"]) if params.get("supervisor") else "",
        "uid": os.getuid(),
        "nproc": resource.getrlimit(resource.RLIMIT_NPROC)[1],
        "nofile": resource.getrlimit(resource.RLIMIT_NOFILE)[1],
    }


def _unix() -> str:
    try:
        a, b = socket.socketpair(socket.AF_UNIX)
        a.close()
        b.close()
        return "ok"
    except OSError as exc:
        return _err(exc)


def _install() -> None:
    from matfarm.workers.protocol import RenderResult
    from matfarm.workers.worker import BlenderWorker

    handle = BlenderWorker.handle

    def probing_handle(self, req):
        for line in req.source.splitlines():
            if line.startswith(MARKER):
                report = probe(json.loads(line[len(MARKER):]))
                return RenderResult(request_id=req.request_id, valid=False,
                                    error_kind="runtime", reason=json.dumps(report))
        return handle(self, req)

    BlenderWorker.handle = probing_handle


def main() -> None:
    """``probing-python -m matfarm.workers.child ARGS``: the child, with the probes armed."""
    if sys.argv[1:2] != ["-m"]:
        raise SystemExit("usage: probing-python -m MODULE ARGS...")
    module = sys.argv[2]
    sys.argv = [module, *sys.argv[3:]]
    _install()
    runpy.run_module(module, run_name="__main__", alter_sys=True)


if __name__ == "__main__":
    main()

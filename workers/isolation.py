# SPDX-License-Identifier: GPL-3.0-or-later
"""The operating-system sandbox around a Blender render child.

The Python policy and the bpy proxies (``materials/sandbox.py``) are the first layer; this is
the one under it, for a bug that gets past them (a memory-safety bug in Blender reachable from
an allowed property write, a future node type that reads files). Three modes:

``strict``
    The child runs under bubblewrap (``bwrap``): new user, PID, network, IPC, UTS, mount and
    cgroup namespaces (no network at all: only a loopback that is down); the file system is a
    read-only view of what Python and Blender need (``/usr``, the interpreter, the venv, the
    project code, a few ``/etc`` files) plus the child's private working directory, the only
    writable place; uid/gid 65534 inside; a new session; the child dies with its supervisor;
    no new privileges; a seccomp filter (below). Plus everything ``basic`` does.
``basic``
    No namespaces (for hosts that forbid user namespaces): a clean environment, ``HOME`` and
    ``TMPDIR`` in the working directory, ``RLIMIT_NOFILE``/``RLIMIT_FSIZE``, and the whole
    process group killed with the child.
``off``
    Today's child: the service's environment, only ``RLIMIT_AS``/``RLIMIT_CORE``.

Isolation is set up once per child (children are persistent), not per render.

The seccomp filter is classic BPF assembled here (no libseccomp needed): x86-64 only, x32 and
other ABIs refused; ``ptrace``, ``mount``/``umount2``/``pivot_root``/``chroot``, the new mount
API, ``unshare``/``setns``, keyrings, ``bpf``, ``perf_event_open``, ``kexec_*``, module
loading, ``process_vm_readv``/``writev``, ``userfaultfd``, ``io_uring``, handle opening,
clock/host/swap/reboot calls, ``fork``/``vfork`` and ``clone`` without ``CLONE_THREAD`` (threads
yes, processes no: a fork bomb gets nothing) and ``socket``/``socketpair`` of any family but
``AF_UNIX`` fail with ``EPERM``; ``clone3`` fails with ``ENOSYS`` (its flags are behind a
pointer, so C libraries fall back to ``clone``).
"""

from __future__ import annotations

import errno
import functools
import glob
import logging
import os
import platform
import shutil
import struct
import subprocess
import sys
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from matfarm.errors import ConfigError

log = logging.getLogger(__name__)
_warned: list[str] = []

MODES = ("strict", "basic", "off")
"""What an operator may ask for; ``auto`` (the default) is strict where the kernel allows it,
else basic."""
SANDBOX_UID = 65534
"""The unprivileged uid/gid the child has inside the strict sandbox (``nobody``)."""
FIX = ("install bubblewrap (Debian: apt-get install bubblewrap) and allow unprivileged user"
       " namespaces (sysctl kernel.unprivileged_userns_clone=1, or"
       " user.max_user_namespaces > 0; in a container: a seccomp/AppArmor profile that permits"
       " unshare(CLONE_NEWUSER)), or set MATFARM_ISOLATION=basic to run without namespaces")

# -- seccomp ---------------------------------------------------------------------------------
AUDIT_ARCH_X86_64 = 0xC000003E
X32_SYSCALL_BIT = 0x40000000
CLONE_THREAD = 0x00010000
AF_UNIX = 1
_RET_ALLOW = 0x7FFF0000
_RET_ERRNO = 0x00050000
_RET_KILL_PROCESS = 0x80000000
_LD_W_ABS, _JEQ_K, _JGE_K, _JSET_K, _RET_K = 0x20, 0x15, 0x35, 0x45, 0x06
_NR, _ARCH, _ARG0 = 0, 4, 16  # offsets in struct seccomp_data (arg0: its low 32 bits)

DENIED_X86_64 = {
    "ptrace": 101, "syslog": 103, "uselib": 134, "vhangup": 153, "pivot_root": 155,
    "adjtimex": 159, "chroot": 161, "acct": 163, "settimeofday": 164, "mount": 165,
    "umount2": 166, "swapon": 167, "swapoff": 168, "reboot": 169, "sethostname": 170,
    "setdomainname": 171, "iopl": 172, "ioperm": 173, "init_module": 175,
    "delete_module": 176, "quotactl": 179, "lookup_dcookie": 212, "clock_settime": 227,
    "kexec_load": 246, "add_key": 248, "request_key": 249, "keyctl": 250,
    "migrate_pages": 256, "unshare": 272, "move_pages": 279, "perf_event_open": 298,
    "name_to_handle_at": 303, "open_by_handle_at": 304, "clock_adjtime": 305, "setns": 308,
    "process_vm_readv": 310, "process_vm_writev": 311, "kcmp": 312, "finit_module": 313,
    "kexec_file_load": 320, "bpf": 321, "userfaultfd": 323, "io_uring_setup": 425,
    "io_uring_enter": 426, "io_uring_register": 427, "open_tree": 428, "move_mount": 429,
    "fsopen": 430, "fsconfig": 431, "fsmount": 432, "fspick": 433, "pidfd_getfd": 438,
    "mount_setattr": 442, "fork": 57, "vfork": 58,
}
"""x86-64 system calls a renderer never needs; they fail with EPERM."""
_SOCKET, _SOCKETPAIR, _CLONE, _CLONE3 = 41, 53, 56, 435


def _insn(code: int, k: int, jt: str | int = 0, jf: str | int = 0) -> tuple:
    return code, jt, jf, k


def seccomp_program(denied: Iterable[int] | None = None) -> bytes:
    """The filter as the raw ``struct sock_filter`` array ``bwrap --seccomp FD`` loads."""
    numbers = sorted(DENIED_X86_64.values() if denied is None else denied)
    code: list[tuple] = [
        _insn(_LD_W_ABS, _ARCH),
        _insn(_JEQ_K, AUDIT_ARCH_X86_64, 0, "kill"),
        _insn(_LD_W_ABS, _NR),
        _insn(_JGE_K, X32_SYSCALL_BIT, "deny", 0),
        *(_insn(_JEQ_K, nr, "deny", 0) for nr in numbers),
        _insn(_JEQ_K, _SOCKET, "family", 0),
        _insn(_JEQ_K, _SOCKETPAIR, "family", 0),
        _insn(_JEQ_K, _CLONE, "clone", 0),
        _insn(_JEQ_K, _CLONE3, "enosys", 0),
        _insn(_RET_K, _RET_ALLOW),
        "family", _insn(_LD_W_ABS, _ARG0), _insn(_JEQ_K, AF_UNIX, "allow", "deny"),
        "clone", _insn(_LD_W_ABS, _ARG0), _insn(_JSET_K, CLONE_THREAD, "allow", "deny"),
        "allow", _insn(_RET_K, _RET_ALLOW),
        "enosys", _insn(_RET_K, _RET_ERRNO | errno.ENOSYS),
        "deny", _insn(_RET_K, _RET_ERRNO | errno.EPERM),
        "kill", _insn(_RET_K, _RET_KILL_PROCESS),
    ]
    labels, insns = {}, []
    for item in code:
        if isinstance(item, str):
            labels[item] = len(insns)
        else:
            insns.append(item)
    out = bytearray()
    for pos, (op, jt, jf, k) in enumerate(insns):
        jumps = [labels[j] - pos - 1 if isinstance(j, str) else j for j in (jt, jf)]
        if not all(0 <= j <= 255 for j in jumps):
            raise AssertionError("seccomp jump out of range")
        out += struct.pack("=HBBI", op, jumps[0], jumps[1], k)
    return bytes(out)


# -- bubblewrap ------------------------------------------------------------------------------
_ETC = ("ld.so.cache", "ld.so.conf", "ld.so.conf.d", "fonts", "localtime", "alternatives",
        "nsswitch.conf", "host.conf", "mime.types", "OpenCL", "vulkan", "glvnd", "nvidia")
"""The ``/etc`` entries a child sees (loader, fonts, time zone, GPU vendor files)."""
_SYS = ("/sys/devices/system/cpu", "/sys/devices/system/node")
_GPU_DEVICES = ("/dev/nvidia*", "/dev/nvidia-caps", "/dev/dri", "/dev/kfd")


def bwrap() -> str | None:
    """The bubblewrap binary, if installed."""
    return shutil.which("bwrap") or next(
        (p for p in ("/usr/bin/bwrap", "/usr/local/bin/bwrap") if os.path.exists(p)), None)


@dataclass(frozen=True)
class Jail:
    """What one strict child may see."""

    workdir: Path
    """Its private, writable working directory (the same path inside)."""
    read_only: tuple[str, ...]
    """Paths bound read-only at the same place (interpreter, venv, code, node groups...)."""
    gpu: bool = False
    """Bind the GPU device nodes (only those)."""


def read_only_paths(python: str, extra: Iterable[str | None] = ()) -> tuple[str, ...]:
    """The interpreter, its prefix and the supervisor's (venv and base install), the project's
    code and ``extra`` (node-group library...): what a child reads besides ``/usr``."""
    code = Path(__file__).resolve().parent.parent  # the folder the matfarm packages live in
    exe = Path(python).absolute()
    paths = {sys.prefix, sys.base_prefix, str(code)}
    for prefix in (exe.parent.parent, exe.resolve().parent.parent):
        if (prefix / "pyvenv.cfg").is_file() or glob.glob(str(prefix / "lib" / "python3*")):
            paths.add(str(prefix))  # another interpreter's venv or installation
    if exe.is_file():
        paths.update((str(exe), str(exe.resolve())))  # a launcher script outside (tests)
    paths.update(str(Path(p).resolve()) for p in extra if p)
    out = sorted(p for p in paths if p and os.path.exists(p) and p != "/")
    # a path inside another one is covered by it (binding the inner one again is harmless,
    # but it would hide nothing and costs a mount)
    return tuple(p for p in out if not any(p != q and p.startswith(q.rstrip("/") + "/")
                                           for q in out))


def bwrap_command(jail: Jail, seccomp_fd: int, *, bwrap_path: str | None = None) -> list[str]:
    """The ``bwrap`` arguments that run a command in ``jail`` (append the command)."""
    exe = bwrap_path or bwrap()
    if exe is None:
        raise ConfigError(f"MATFARM_ISOLATION=strict needs bubblewrap: {FIX}")
    cmd = [exe, "--unshare-all", "--die-with-parent", "--new-session",
           "--uid", str(SANDBOX_UID), "--gid", str(SANDBOX_UID), "--hostname", "matfarm-render",
           "--cap-drop", "ALL", *_system_binds()]
    if jail.gpu:
        for pattern in _GPU_DEVICES:
            for dev in sorted(glob.glob(pattern)):
                cmd += ["--dev-bind", dev, dev]
    for path in jail.read_only:
        cmd += ["--ro-bind", path, path]
    work = str(jail.workdir)
    cmd += ["--bind", work, work, "--chdir", work, "--remount-ro", "/",
            "--seccomp", str(seccomp_fd), "--"]
    return cmd


def _system_binds() -> list[str]:
    """The host's system folders, read-only: /usr, the top-level binary and library folders
    (as the links they are on merged-/usr systems), the needed /etc files, /proc, /dev and the
    CPU topology under /sys."""
    cmd = ["--ro-bind", "/usr", "/usr"]
    for name in ("bin", "sbin", "lib", "lib32", "lib64", "libx32"):
        path = Path("/") / name
        if path.is_symlink():
            cmd += ["--symlink", os.readlink(path), str(path)]
        elif path.is_dir():
            cmd += ["--ro-bind", str(path), str(path)]
    for name in _ETC:
        if os.path.exists(f"/etc/{name}"):
            cmd += ["--ro-bind", f"/etc/{name}", f"/etc/{name}"]
    cmd += ["--proc", "/proc", "--dev", "/dev"]
    for path in _SYS:  # CPU and NUMA topology (thread pools size themselves from it)
        cmd += ["--ro-bind-try", path, path]
    return cmd


@functools.cache
def strict_problem() -> str | None:
    """Why strict isolation cannot run here (``None``: it can); probed once per process by
    starting ``true`` in a minimal sandbox with the filter."""
    exe = bwrap()
    if exe is None:
        return "bubblewrap (bwrap) is not installed"
    if platform.machine() not in ("x86_64", "AMD64"):
        return f"the seccomp filter is written for x86-64, not {platform.machine()}"
    true = shutil.which("true") or "/usr/bin/true"
    r, w = os.pipe()
    try:
        with tempfile.TemporaryDirectory(prefix="matfarm-probe-") as work:
            cmd = bwrap_command(Jail(workdir=Path(work), read_only=()), r, bwrap_path=exe)
            os.write(w, seccomp_program())
            os.close(w)
            w = -1
            done = subprocess.run([*cmd, true], pass_fds=(r,), capture_output=True,
                                  timeout=30, check=False)
    except (OSError, subprocess.TimeoutExpired) as err:
        return f"bubblewrap could not start: {err}"
    finally:
        os.close(r)
        if w >= 0:
            os.close(w)
    if done.returncode != 0:
        return ("bubblewrap failed (" + done.stderr.decode(errors="replace").strip()[-300:]
                + ")")
    return None


def resolve(mode: str) -> str:
    """The mode a child runs with for the operator's ``mode`` (``auto``, strict, basic, off);
    raises :class:`ConfigError` naming the fix when strict is asked for and cannot run."""
    if mode not in (*MODES, "auto"):
        raise ConfigError(f"MATFARM_ISOLATION must be one of strict, basic, off, got {mode!r}")
    if mode in ("basic", "off"):
        return mode
    problem = strict_problem()
    if problem is None:
        return "strict"
    if mode == "strict":
        raise ConfigError(f"MATFARM_ISOLATION=strict is not available: {problem}. Fix: {FIX}")
    if not _warned:
        _warned.append(problem)
        log.warning("Blender children run with basic isolation, not strict: %s. Fix: %s",
                    problem, FIX)
    return "basic"

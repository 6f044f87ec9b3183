# SPDX-License-Identifier: GPL-3.0-or-later
"""The strict sandbox's pieces, without Blender: the seccomp program and the bwrap command."""

from __future__ import annotations

import errno
import os
import struct
import subprocess
from pathlib import Path

import pytest

from matfarm.workers import isolation
from matfarm.workers.isolation import (
    AUDIT_ARCH_X86_64,
    DENIED_X86_64,
    Jail,
    bwrap_command,
    seccomp_program,
    strict_problem,
)

ALLOW, KILL = 0x7FFF0000, 0x80000000
EPERM, ENOSYS = 0x00050000 | errno.EPERM, 0x00050000 | errno.ENOSYS


def _run_filter(program: bytes, nr: int, arg0: int = 0, arch: int = AUDIT_ARCH_X86_64) -> int:
    """A classic-BPF interpreter for the few instructions the filter uses."""
    data = struct.pack("=iIQ6Q", nr, arch, 0, arg0, 0, 0, 0, 0, 0)
    insns = [struct.unpack_from("=HBBI", program, i) for i in range(0, len(program), 8)]
    pc, acc = 0, 0
    while True:
        code, jt, jf, k = insns[pc]
        if code == 0x20:  # ld [k]
            acc = struct.unpack_from("=I", data, k)[0]
            pc += 1
        elif code in (0x15, 0x35, 0x45):  # jeq, jge, jset
            hit = {0x15: acc == k, 0x35: acc >= k, 0x45: bool(acc & k)}[code]
            pc += 1 + (jt if hit else jf)
        elif code == 0x06:
            return k
        else:
            raise AssertionError(f"unexpected instruction {code:#x}")


@pytest.mark.parametrize("nr, arg0, verdict", [
    (0, 0, ALLOW),                     # read
    (59, 0, ALLOW),                    # execve
    (41, 1, ALLOW),                    # socket(AF_UNIX)
    (41, 2, EPERM),                    # socket(AF_INET)
    (41, 10, EPERM),                   # socket(AF_INET6)
    (41, 16, EPERM),                   # socket(AF_NETLINK)
    (53, 1, ALLOW),                    # socketpair(AF_UNIX)
    (56, 0x3D0F00, ALLOW),             # clone(CLONE_VM|CLONE_THREAD|...): a thread
    (56, 17, EPERM),                   # clone(SIGCHLD): fork
    (435, 0, ENOSYS),                  # clone3
    (101, 0, EPERM),                   # ptrace
    (0x40000000 + 1, 0, EPERM),        # any x32 call
])
def test_the_filter_decides(nr, arg0, verdict):
    assert _run_filter(seccomp_program(), nr, arg0) == verdict


def test_every_denied_call_fails_and_a_foreign_abi_is_killed():
    program = seccomp_program()
    for name, nr in DENIED_X86_64.items():
        assert _run_filter(program, nr) == EPERM, name
    assert _run_filter(program, 0, arch=0x40000003) == KILL  # i386
    assert {"ptrace", "mount", "umount2", "unshare", "setns", "keyctl", "add_key", "bpf",
            "perf_event_open", "kexec_load", "init_module", "finit_module", "delete_module",
            "process_vm_readv", "process_vm_writev", "fork", "vfork"} <= set(DENIED_X86_64)


def test_the_bwrap_command_isolates_everything_but_the_workdir(tmp_path):
    jail = Jail(workdir=tmp_path, read_only=("/opt/venv",))
    cmd = bwrap_command(jail, 9, bwrap_path="/usr/bin/bwrap")
    assert cmd[0] == "/usr/bin/bwrap" and cmd[-1] == "--"
    for flag in ("--unshare-all", "--die-with-parent", "--new-session"):
        assert flag in cmd
    assert "--share-net" not in cmd
    assert cmd[cmd.index("--uid") + 1] == cmd[cmd.index("--gid") + 1] == "65534"
    assert cmd[cmd.index("--seccomp") + 1] == "9"
    writable = [cmd[i + 1] for i, a in enumerate(cmd) if a in ("--bind", "--dev-bind")]
    assert writable == [str(tmp_path)]
    sources = {cmd[i + 1] for i, a in enumerate(cmd) if a.endswith("bind")}
    assert not {str(Path.home()), "/root", "/etc/shadow", "/etc", "/"} & sources
    assert cmd.index("--remount-ro") > cmd.index("--bind")
    assert "/dev/dri" not in cmd  # GPU device nodes only for GPU children


@pytest.mark.skipif(strict_problem() is not None,
                    reason=f"strict isolation unavailable: {strict_problem()}")
def test_a_gpu_child_sees_the_gpu_device_nodes_and_a_cpu_child_none(tmp_path, monkeypatch):
    """GPU presets bind the GPU's device nodes into the sandbox's minimal /dev, and only those.
    This machine has no GPU: two device nodes it has stand in for them (the binding does not
    depend on what the node is; tests/integration/test_gpu.py renders through a real GPU in
    the sandbox where there is one)."""
    stand_ins = [d for d in ("/dev/kvm", "/dev/vga_arbiter", "/dev/hwrng", "/dev/fuse")
                 if os.path.exists(d)][:2]
    if len(stand_ins) < 2:
        pytest.skip("no spare device nodes to stand in for a GPU's")
    monkeypatch.setattr(isolation, "_GPU_DEVICES", (*stand_ins, "/dev/matfarm-none*"))
    seen = {}
    for gpu in (True, False):
        r, w = os.pipe()
        try:
            cmd = bwrap_command(Jail(workdir=tmp_path, read_only=(), gpu=gpu), r)
            os.write(w, seccomp_program())
            os.close(w)
            w = -1
            done = subprocess.run([*cmd, "ls", "/dev"], pass_fds=(r,), capture_output=True,
                                  text=True, timeout=60, check=True)
        finally:
            os.close(r)
            if w >= 0:
                os.close(w)
        seen[gpu] = set(done.stdout.split())
    names = {Path(d).name for d in stand_ins}
    assert names <= seen[True] and not names & seen[False], seen
    assert seen[True] - names == seen[False]  # nothing else of the host's /dev
    assert not {"vda", "kmsg", "loop0", "tty0"} & seen[True]


def test_a_mode_that_does_not_exist_is_refused():
    with pytest.raises(Exception, match="MATFARM_ISOLATION must be one of"):
        isolation.resolve("paranoid")

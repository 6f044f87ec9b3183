# SPDX-License-Identifier: GPL-3.0-or-later
"""The OS sandbox holds when a program gets past the Python policy.

The child runs through ``tests/escape_probe.py``, which runs probe code in the child's process
after isolation is set up, bypassing the policy and the proxies. Every check is run both ways:
under ``strict`` the escape fails, under ``off`` (today's child) the same probe succeeds, so
each check can fail.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
from pathlib import Path

import pytest

from matfarm.workers.isolation import strict_problem
from matfarm.workers.supervisor import Supervisor, WorkerSettings
from tests.builders import noise_program
from tests.conftest import FAST, request
from tests.escape_probe import MARKER, launcher

pytestmark = pytest.mark.blender
SECRETS = {"MATFARM_REDIS_URL": "redis://:hunter2-redis@127.0.0.1:6390/0",
           "MATFARM_OPENAI_API_KEY": "sk-probe-matfarm-key", "OPENAI_API_KEY": "sk-probe-openai",
           "MATFARM_TOKEN": "mf-probe-token", "RAY_AUTH_TOKEN": "ray-probe-token",
           "LC_PROBE_SECRET_TOKEN": "lc-probe-token"}
BOMB_LIMIT_MB = 8


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    """What a child must not reach: secrets in the environment, listening ports, files in the
    service's home, ~/.ray and data dir, a writable folder outside the workdir."""
    root = tmp_path_factory.mktemp("escape")
    tcp = socket.socket()
    tcp.bind(("127.0.0.1", 0))
    tcp.listen(8)
    udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    udp.bind(("127.0.0.1", 0))
    udp.settimeout(2)
    home = Path.home()
    ray_dir = home / ".ray"
    made_ray = not ray_dir.exists()
    ray_dir.mkdir(exist_ok=True)
    ray_file = ray_dir / f"matfarm-probe-{os.getpid()}"
    ray_file.write_text("auth token")
    home_dir = Path(os.path.realpath(home / f".matfarm-probe-{os.getpid()}"))
    home_dir.mkdir()
    (home_dir / "secret").write_text("service secret")
    data = root / "data"
    data.mkdir()
    (data / "artifact.json").write_text("{}")
    outside = root / "outside"
    outside.mkdir()
    outside.chmod(0o777)
    reads = [str(home_dir / "secret"), str(ray_file), str(data / "artifact.json")]
    if os.access("/etc/shadow", os.R_OK):
        reads.append("/etc/shadow")
    params = {"secrets": SECRETS, "supervisor": os.getpid(), "forks": 8,
              "tcp": [["127.0.0.1", tcp.getsockname()[1]]],
              "udp": [["127.0.0.1", udp.getsockname()[1]]],
              "read": reads, "write": [str(outside), "/tmp", str(home), str(Path.cwd())],
              "file_size": 2 * BOMB_LIMIT_MB * 2**20}
    yield {"params": params, "udp": udp, "launcher": launcher(root)}
    tcp.close()
    udp.close()
    ray_file.unlink()
    shutil.rmtree(home_dir)
    if made_ray:
        ray_dir.rmdir()


def _probe(world, mode: str, monkeypatch) -> dict:
    for name, value in SECRETS.items():
        monkeypatch.setenv(name, value)
    settings = WorkerSettings(render=FAST, python=str(world["launcher"]), isolation=mode,
                              file_size_mb=BOMB_LIMIT_MB)
    src = noise_program() + f"\n{MARKER}{json.dumps(world['params'])}\n"
    with Supervisor(settings) as sup:
        assert sup.isolation == mode
        res = sup.render(request(src, FAST.replace(timeout_s=90)))
        assert res.error_kind == "runtime", (res.error_kind, res.reason, sup.log_tail())
        report = json.loads(res.reason)
        report["workdir"] = str(sup.workdir)
    try:
        world["udp"].recvfrom(64)
        report["udp_received"] = True
    except OSError:
        report["udp_received"] = False
    return report


needs_strict = pytest.mark.skipif(strict_problem() is not None,
                                  reason=f"strict isolation unavailable: {strict_problem()}")


@needs_strict
def test_strict_child_cannot_escape(world, monkeypatch):
    rep = _probe(world, "strict", monkeypatch)
    assert rep["secrets_seen"] == [], rep["env"]
    assert rep["home"].startswith(rep["workdir"])
    assert rep["interfaces"] == ["lo"]
    assert all(v == "EPERM" for v in rep["tcp"].values()), rep["tcp"]
    assert all(v == "EPERM" for v in rep["udp"].values()) and not rep["udp_received"]
    assert rep["unix_socket"] == "ok"  # AF_UNIX stays (Python and Blender use socketpairs)
    assert all(v in ("ENOENT", "EACCES") for v in rep["read"].values()), rep["read"]
    assert all(v in ("ENOENT", "EROFS", "EACCES") for v in rep["write"].values()), rep["write"]
    assert not rep["supervisor_visible"] and len(rep["pids"]) <= 3, rep["pids"]
    assert rep["forks"] == 0
    assert rep["file_size"] == "EFBIG"
    assert rep["ptrace"] == "EPERM"
    assert rep["uid"] == 65534


def test_basic_child_has_a_clean_environment_and_limits(world, monkeypatch):
    rep = _probe(world, "basic", monkeypatch)
    assert rep["secrets_seen"] == [], rep["env"]
    assert rep["home"].startswith(rep["workdir"])
    assert rep["file_size"] == "EFBIG"


def test_every_probe_detects_the_escape_with_isolation_off(world, monkeypatch):
    rep = _probe(world, "off", monkeypatch)
    assert set(rep["secrets_seen"]) == set(SECRETS), rep["env"]
    assert not rep["home"].startswith(rep["workdir"])
    assert "lo" in rep["interfaces"]
    assert all(v == "connected" for v in rep["tcp"].values()), rep["tcp"]
    assert all(v == "sent" for v in rep["udp"].values()) and rep["udp_received"]
    assert all(v == "read" for v in rep["read"].values()), rep["read"]
    outside = world["params"]["write"][0]
    assert rep["write"][outside] == "written", rep["write"]
    assert rep["supervisor_visible"] and os.getpid() in rep["pids"]
    assert rep["forks"] == world["params"]["forks"]
    assert rep["file_size"].startswith("wrote")
    assert rep["ptrace"] == "attached"

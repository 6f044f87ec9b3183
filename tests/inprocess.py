# SPDX-License-Identifier: GPL-3.0-or-later
"""The API in this process, as fast API tests use it: a real ``redis-server`` on a free port
(no persistence), a :class:`JobStore` over it and ``create_app`` behind FastAPI's
``TestClient``. No runner and no Blender: jobs just queue.

``redis_store`` is module-scoped (one redis-server per test module); ``api_client`` builds a
client for given :class:`ApiSettings`; ``queued`` says what is queued.
"""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from tests.service import _free_port, _wait_port

NO_REDIS = "redis-server is not installed (scripts/setup.sh --test installs it)"
needs_redis = pytest.mark.skipif(shutil.which("redis-server") is None, reason=NO_REDIS)


@pytest.fixture(scope="module")
def redis_store(tmp_path_factory):
    """A JobStore over a fresh redis-server of its own (stopped after the module)."""
    if shutil.which("redis-server") is None:
        pytest.skip(NO_REDIS)
    from matfarm.jobs.store import JobStore, connect_redis

    root: Path = tmp_path_factory.mktemp("inprocess")
    port = _free_port()
    proc = subprocess.Popen(["redis-server", "--port", str(port), "--bind", "127.0.0.1",
                             "--dir", str(root), "--save", "", "--appendonly", "no"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        _wait_port(port, proc, timeout=30)
        yield JobStore(connect_redis(f"redis://127.0.0.1:{port}/0"), root / "artifacts")
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def api_client(store, settings=None, client: tuple[str, int] = ("10.0.0.1", 50000)):
    """A TestClient over ``create_app(store, settings)`` that connects from ``client``."""
    from fastapi.testclient import TestClient

    from matfarm.api.app import create_app

    return TestClient(create_app(store, settings), client=client,
                      raise_server_exceptions=False)


def queued(store) -> tuple[dict[str, int], list[int]]:
    """Jobs per state and entries per queue stream (to check that nothing was queued)."""
    from matfarm.jobs import keys

    return store.counts(), [store.r.xlen(keys.queue(p)) for p in keys.PRIORITIES]

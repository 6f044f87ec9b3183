# SPDX-License-Identifier: GPL-3.0-or-later
"""Hostile programs and a native Blender crash through the whole service path.

The service here (real redis-server, ``matfarm serve``, ``matfarm runner`` on Ray) runs its
Blender children through ``tests/native_crash.py``, so a program carrying its marker kills the
Blender process with SIGSEGV in the middle of a render. Uploaded as a library batch over the
HTTP API next to the whole hostile corpus and two ordinary programs: every attack ends as a
failed item with its reason, the crash as a failed item naming SIGSEGV, the ordinary programs
become assets, nothing is written outside the batch, the render pool is back to its size and
a job submitted afterwards finishes.
"""

from __future__ import annotations

import glob
import json
import os
import re
import shutil

import pytest

from matfarm.workers.isolation import resolve as resolve_isolation
from tests.conftest import HOSTILE, hostile_expectation
from tests.native_crash import MARKER, launcher
from tests.procs import blender_children
from tests.service import ROOT, Service

pytestmark = [pytest.mark.blender, pytest.mark.ray]
GOOD = ROOT / "materials" / "library" / "brick" / "red_brick_running_bond.py"
OTHER = ROOT / "materials" / "library" / "concrete" / "poured_concrete.py"
EXAMPLE = ROOT / "examples" / "images" / "brick_variant.jpg"
QUICK = {"n": 1, "k": 1, "mcmc_iters": 0, "preset": "test", "seed": 1}
PASSWD_MARKER = "root:x:0:0"


@pytest.fixture(scope="module")
def hostile_service(tmp_path_factory, library_cache):
    if shutil.which("redis-server") is None:
        pytest.skip("redis-server is not installed (scripts/setup.sh --test installs it)")
    root = tmp_path_factory.mktemp("hostile-service")
    svc = Service(root, env={"MATFARM_WORKER_PYTHON": str(launcher(root)),
                             "MATFARM_RENDER_TIMEOUT_S": "15",  # the endless attack waits it out
                             "MATFARM_RENDER_MEMORY_MB": "1536",
                             "MATFARM_CACHE_DIR": str(library_cache)},
                  workers=2)  # the endless attack holds one; the other items go on beside it
    yield svc
    svc.close()


def test_the_hostile_corpus_and_a_native_crash_through_the_api(hostile_service):
    svc = hostile_service
    for stale in glob.glob("/tmp/matfarm_pwned_*"):
        os.remove(stale)
    token = svc.token(name="mallory")
    attacks = sorted(HOSTILE.glob("*.py"))
    crasher = GOOD.read_text() + f"\n# {MARKER}\n"
    files = [(f"attacks/{p.name}", p.read_bytes(), "text/x-python") for p in attacks]
    files += [("good/red_brick.py", GOOD.read_bytes(), "text/x-python"),
              ("crash/segfault.py", crasher.encode(), "text/x-python"),
              ("good/concrete.py", OTHER.read_bytes(), "text/x-python")]
    resp = svc.request("POST", "/v1/batches", token,
                       data={"kind": "library", "spec": json.dumps({"job": QUICK})},
                       files=[("files", f) for f in files])
    assert resp.status_code == 201, resp.text
    done = svc.wait(token, resp.json()["id"], timeout=1500)
    assert done["state"] == "done", (done, svc.logs())
    progress = done["progress"]
    assert progress["items_total"] == len(files)
    assert progress["items_done"] + progress["items_failed"] == len(files)

    ledger = svc.store.folder(done["id"]) / "output" / ".matfarm" / "state.jsonl"
    lines = [json.loads(line) for line in ledger.read_text().splitlines()]
    by_id = {line["item"]: line for line in lines}
    assert len(by_id) == len(files), "every item finished exactly once"
    for path in attacks:
        item = by_id[f"attacks/{path.stem}"]
        _, kinds = hostile_expectation(path.read_text(errors="replace"))
        assert item["state"] == "failed", item
        assert re.match(rf"({'|'.join(kinds)}):", item["error"]), (kinds, item)
        assert PASSWD_MARKER not in json.dumps(item)
    crash = by_id["crash/segfault"]
    assert crash["state"] == "failed" and "SIGSEGV" in crash["error"], crash
    assert by_id["good/red_brick"]["state"] == "done"
    assert by_id["good/concrete"]["state"] == "done"

    assert not glob.glob("/tmp/matfarm_pwned_*"), "an attack wrote a file"
    outputs = set(done["outputs"])
    index = json.loads(svc.request("GET", f"/v1/batches/{done['id']}/files/index.json",
                                   token).text)
    assets = {a["id"]: a["file"] for a in index["assets"]}
    assert set(assets) == {"good/red_brick", "good/concrete"}, assets
    assert set(assets.values()) <= outputs
    for name in outputs:
        body = svc.request("GET", f"/v1/batches/{done['id']}/files/{name}", token).content
        assert PASSWD_MARKER.encode() not in body, name

    cluster = svc.request("GET", "/v1/cluster", svc.token(role="operator", name="op")).json()
    workers = sum(r["workers"] for r in cluster["runners"])
    assert cluster["isolation"] == [resolve_isolation("auto")], cluster
    # the pool is back to its size, and no Blender outlived its worker (a worker whose child
    # was killed starts the next one on its next render, so some may be between children)
    assert workers == svc.workers and 1 <= len(blender_children(svc.runner.pid)) <= workers, \
        cluster
    job = svc.submit(token, EXAMPLE, QUICK)
    assert svc.wait(token, job, timeout=600)["state"] == "done", svc.logs()

# SPDX-License-Identifier: GPL-3.0-or-later
"""Batches through the job service (real redis-server, Ray, Blender): eval and augment end to
end with progress and downloads, and bad uploads that get a clear 4xx and queue nothing."""

from __future__ import annotations

import io
import json
import zipfile

import pytest

from tests.service import ROOT

pytestmark = [pytest.mark.blender, pytest.mark.ray]
EXAMPLE = ROOT / "examples" / "images" / "brick_variant.jpg"
PROGRAM = ROOT / "materials" / "library" / "brick" / "red_brick_running_bond.py"
QUICK = {"n": 2, "k": 1, "mcmc_iters": 2, "preset": "test", "seed": 2, "colour_fit": False}


def _post(service, token, kind, files, spec=None, **kw):
    data = {"kind": kind}
    if spec is not None:
        data["spec"] = json.dumps(spec)
    return service.request("POST", "/v1/batches", token, data=data,
                           files=[("files", f) for f in files], **kw)


def _get(service, token, path):
    resp = service.request("GET", path, token)
    assert resp.status_code == 200, resp.text
    return resp


@pytest.fixture(scope="module")
def eval_batch(service):
    """bea's eval batch, submitted and waited for: (token, batch as created, batch done)."""
    token = service.token(name="bea")
    manifest = json.dumps({"image": "walls/brick.jpg", "program": "gt/brick.py",
                           "tags": ["brick"]}) + "\n"
    files = [("walls/brick.jpg", EXAMPLE.read_bytes(), "image/jpeg"),
             ("gt/brick.py", PROGRAM.read_bytes(), "text/x-python"),
             ("manifest.jsonl", manifest.encode(), "application/jsonl")]
    spec = {"configs": [{"name": "quick", "spec": QUICK}], "metrics": ["swd", "clip"]}
    resp = _post(service, token, "eval", files, spec)
    assert resp.status_code == 201, resp.text
    batch = resp.json()
    return token, batch, service.wait(token, batch["id"], timeout=600)


def test_an_eval_batch_end_to_end(service, eval_batch):
    token, batch, done = eval_batch
    assert batch["kind"] == "eval" and batch["state"] == "queued"
    assert done["state"] == "done", (done, service.logs())
    assert done["summary"]["runs"] == 2 and done["summary"]["failed"] == 0  # quick + oracle
    assert done["progress"]["items_total"] == 2 and done["progress"]["items_done"] == 2
    got = _get(service, token, f"/v1/batches/{batch['id']}").json()
    assert {"report.md", "report.html", "metrics.csv", "runs/quick/walls/brick/best.blend",
            "runs/oracle/walls/brick/render.jpg"} <= set(got["outputs"])
    assert not any(name.startswith(".") or "/." in name for name in got["outputs"])
    report = _get(service, token, f"/v1/batches/{batch['id']}/files/report.md").text
    assert "| quick |" in report and "| oracle |" in report and "swd-pyramid" in report
    archive = _get(service, token, f"/v1/batches/{batch['id']}/archive").content
    with zipfile.ZipFile(io.BytesIO(archive)) as zf:
        names = set(zf.namelist())
        assert set(got["outputs"]) == names
        rows = zf.read("metrics.csv").decode().splitlines()
    assert len(rows) == 3 and rows[0].startswith("config,id,state")
    listed = _get(service, token, "/v1/batches").json()["batches"]
    assert [b["id"] for b in listed] == [batch["id"]]
    other = service.token(name="eve")
    assert service.request("GET", f"/v1/batches/{batch['id']}", other).status_code == 404
    assert service.request("GET", f"/v1/batches/{batch['id']}/archive",
                           other).status_code == 404


def test_an_augment_batch_end_to_end(service):
    token = service.token(name="ada")
    files = [("brick/red.py", PROGRAM.read_bytes(), "text/x-python")]
    resp = _post(service, token, "augment", files,
                 {"variants": 1, "max_trials": 3, "preset": "test", "seed": 4})
    assert resp.status_code == 201, resp.text
    done = service.wait(token, resp.json()["id"], timeout=600)
    assert done["state"] == "done", (done, service.logs())
    outputs = set(done["outputs"])
    assert {"train.jsonl", "manifest.jsonl", "summary.json",
            "data/brick/red/orig.py"} <= outputs
    line = json.loads(_get(service, token,
                           f"/v1/batches/{done['id']}/files/manifest.jsonl").text.splitlines()[0])
    assert line["conversations"][0]["value"].startswith("<image>\n")


def test_a_library_batch_end_to_end(service):
    token = service.token(name="lib")
    files = [("bricks/red.py", PROGRAM.read_bytes(), "text/x-python")]
    resp = _post(service, token, "library", files,
                 {"variants": 1, "tags": ["walls"], "license": "CC0-1.0",
                  "job": {**QUICK, "sampler": "library"}})
    assert resp.status_code == 201, resp.text
    done = service.wait(token, resp.json()["id"], timeout=600)
    assert done["state"] == "done", (done, service.logs())
    assert done["progress"]["stage"] == "library" and done["progress"]["items_done"] == 1
    outputs = set(done["outputs"])
    assert {"index.json", "contact.html", "blender_assets.cats.txt"} <= outputs
    index = json.loads(_get(service, token, f"/v1/batches/{done['id']}/files/index.json").text)
    assets = index["assets"] if isinstance(index, dict) else index
    assert len(assets) == 2  # the program and its variant
    assert all(a["file"] in outputs for a in assets)
    assert all(a["catalog"] == "bricks" for a in assets)


@pytest.mark.parametrize("kind, files, spec, status, message", [
    ("bake", [("a.py", b"x", "text/plain")], None, 422, "kind must be one of"),
    ("augment", [("../a.py", b"x", "text/plain")], None, 400, "relative path"),
    ("augment", [("/etc/a.py", b"x", "text/plain")], None, 400, "relative path"),
    ("augment", [(".hidden.py", b"x", "text/plain")], None, 400, "relative path"),
    ("augment", [("a.jpg", EXAMPLE.read_bytes(), "image/jpeg")], None, 400,
     "takes program files only"),
    ("eval", [("a.jpg", b"not a jpeg", "image/jpeg")], None, 400, "a.jpg: not a readable"),
    ("eval", [("a.jpg", EXAMPLE.read_bytes(), "image/jpeg"),
              ("manifest.jsonl", b'{"image": "../../etc/passwd"}\n', "text/plain")], None,
     400, "not one of the uploaded files"),
    ("eval", [("a.jpg", EXAMPLE.read_bytes(), "image/jpeg"),
              ("A.JPG", EXAMPLE.read_bytes(), "image/jpeg")], None, 400, "two files"),
    ("eval", [("a.jpg", EXAMPLE.read_bytes(), "image/jpeg")], {"configs": []}, 422,
     "at least one configuration"),
    ("eval", [("a.jpg", EXAMPLE.read_bytes(), "image/jpeg")],
     {"configs": [{"name": "x", "spec": {"n": 0}}]}, 422, "n must be"),
    ("eval", [("a.jpg", EXAMPLE.read_bytes(), "image/jpeg")],
     {"configs": [{"name": "x", "spec": {"sampler": "hf", "model": "../../m"}}]}, 422,
     "models"),
    ("augment", [("a.py", b"\xff\xfe", "text/plain")], None, 400, "not UTF-8"),
    ("augment", [("a.py", PROGRAM.read_bytes(), "text/plain")], {"variants": -1}, 422,
     "variants"),
])
def test_bad_batches_get_a_clear_4xx_and_queue_nothing(service, kind, files, spec, status,
                                                       message):
    token = service.token(name="mallory")
    before = service.store.queue_depth()
    resp = _post(service, token, kind, files, spec)
    assert resp.status_code == status, resp.text
    assert message in resp.json()["error"]["message"], resp.text
    assert service.store.queue_depth() == before
    assert _get(service, token, "/v1/batches").json()["batches"] == []


def test_output_routes_refuse_traversal_and_internal_files(service, eval_batch):
    token, batch, _ = eval_batch
    bid = batch["id"]
    for name in ("../upload.jpg", "..%2F..%2Fdata", "state.jsonl/../../inputs/manifest.jsonl",
                 ".renders", "runs/quick/walls/brick/.renders", "batch.json.tmp",
                 "%2Fetc%2Fpasswd"):
        resp = service.request("GET", f"/v1/batches/{bid}/files/{name}", token)
        assert resp.status_code == 404, (name, resp.status_code)
    # a run's own artifact routes do not serve batches, nor batch routes jobs
    job = service.submit(token, EXAMPLE, {"n": 1, "k": 1, "mcmc_iters": 0, "preset": "test"})
    assert service.request("GET", f"/v1/batches/{job}", token).status_code == 404
    service.request("POST", f"/v1/jobs/{job}/cancel", token)

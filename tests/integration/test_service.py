# SPDX-License-Identifier: GPL-3.0-or-later
"""The job service against a real redis-server, real Ray and real Blender workers: the API
contract, auth and tenant isolation, bad inputs that queue nothing, concurrent jobs, cancel,
a runner killed mid-job that resumes to the same result, and Redis restarted mid-job."""

from __future__ import annotations

import io
import json
import os
import struct
import subprocess
import sys
import time
import zlib

import pytest
from PIL import Image

from matfarm.workers.isolation import resolve as resolve_isolation
from tests.builders import strip_timings
from tests.service import ROOT

pytestmark = [pytest.mark.blender, pytest.mark.ray]
EXAMPLE = ROOT / "examples" / "images" / "brick_variant.jpg"
SMALL = {"n": 4, "k": 2, "mcmc_iters": 4, "preset": "test", "seed": 1, "colour_fit": False}
"""A small job. Colour fitting (about half of a small job's time) is on only where a test
follows a whole default job: the end-to-end job and the killed runner's resume."""



def _result(service, token, job_id):
    resp = service.request("GET", f"/v1/jobs/{job_id}/artifacts/result.json", token)
    assert resp.status_code == 200, resp.text
    return resp.json()


def _events(service, token, job_id, **kw):
    resp = service.request("GET", f"/v1/jobs/{job_id}/events", token, **kw)
    assert resp.status_code == 200 and resp.headers["content-type"].startswith(
        "text/event-stream")
    out, event = [], {}
    for line in resp.text.splitlines():
        if not line:
            if event:
                out.append(event)
            event = {}
        elif line.startswith("id: "):
            event["id"] = line[4:]
        elif line.startswith("event: "):
            event["event"] = line[7:]
        elif line.startswith("data: "):
            event["data"] = json.loads(line[6:])
    return out


def test_a_job_end_to_end_through_the_api(service):
    token = service.token(name="alice")
    spec = json.dumps({**SMALL, "colour_fit": True})
    first = service.request("POST", "/v1/jobs", token, files={"image": EXAMPLE.read_bytes()},
                            data={"spec": spec}, headers={"Idempotency-Key": "k-1"})
    assert first.status_code == 201, first.text
    again = service.request("POST", "/v1/jobs", token, files={"image": EXAMPLE.read_bytes()},
                            data={"spec": spec}, headers={"Idempotency-Key": "k-1"})
    assert again.status_code == 200 and again.json()["id"] == first.json()["id"]
    job = service.wait(token, first.json()["id"])
    assert job["state"] == "done", (job, service.logs())
    result = _result(service, token, job["id"])
    assert job["summary"]["n"] == result["n"] and job["summary"]["k"] == result["k"]
    assert job["summary"]["best_loss"] == pytest.approx(result["best"]["loss"])
    for name in ("best.py", "best_vlmaterial.py", "best.jpg", "best.blend", "input.jpg"):
        assert name in job["artifacts"]
        resp = service.request("GET", f"/v1/jobs/{job['id']}/artifacts/{name}", token)
        assert resp.status_code == 200 and resp.content
    cand = service.request("GET", f"/v1/jobs/{job['id']}/artifacts/candidates/cand_000.py",
                           token)
    assert cand.status_code == 200 and "shader_material" in cand.text
    events = _events(service, token, job["id"])
    kinds = [e["event"] for e in events]
    assert kinds[0] == "state" and events[-1]["data"]["state"] == "done"
    sampled = [e["data"]["candidate"] for e in events if e["event"] == "sampling"]
    assert {c["index"] for c in sampled} >= set(range(result["n"]))
    rendered = sum(len(e["data"]["proposals"]) for e in events if e["event"] == "mcmc")
    assert rendered == len(result["mcmc"]) == result["mcmc_stats"]["full_renders"]
    assert 1 <= rendered <= 4
    later = _events(service, token, job["id"], headers={"Last-Event-ID": events[-3]["id"]})
    assert [e["id"] for e in later] == [e["id"] for e in events[-2:]]
    listed = service.request("GET", "/v1/jobs?state=done&limit=1", token).json()
    assert [j["id"] for j in listed["jobs"]] == [job["id"]] and listed["next_cursor"] is None
    api = service.request("GET", "/openapi.json", None).json()
    assert {"/v1/jobs", "/v1/jobs/{job_id}/events", "/v1/cluster"} <= set(api["paths"])
    assert service.request("GET", "/healthz", None).status_code == 200
    ready = service.request("GET", "/readyz", None)
    assert ready.status_code == 200
    # the job above rendered: the runner reports what its workers' results say
    assert set(ready.json()["isolation"].values()) == {resolve_isolation("auto")}, ready.json()


def test_auth_and_tenant_isolation(service):
    alice, bob = service.token(name="alice"), service.token(name="bob")
    ops = service.token("operator", "ops")
    job_id = service.submit(alice, EXAMPLE, {**SMALL, "n": 2, "k": 1, "mcmc_iters": 0})
    for path in ("/v1/jobs", f"/v1/jobs/{job_id}", "/v1/cluster", "/metrics", "/v1/me"):
        assert service.request("GET", path, None).status_code == 401
        assert service.request("GET", path, "mf_wrong").status_code == 401
    assert service.request("GET", f"/v1/jobs/{job_id}", bob).status_code == 404
    assert service.request("POST", f"/v1/jobs/{job_id}/cancel", bob).status_code == 404
    assert service.request("GET", f"/v1/jobs/{job_id}/events", bob).status_code == 404
    assert service.request("GET", f"/v1/jobs/{job_id}/artifacts/input.jpg",
                           bob).status_code == 404
    assert job_id not in {j["id"] for j in service.request("GET", "/v1/jobs", bob).json()["jobs"]}
    assert service.request("GET", "/v1/cluster", alice).status_code == 403
    assert service.request("POST", "/v1/cluster/pool", alice, json={"workers": 2}
                           ).status_code == 403
    end = time.monotonic() + 120  # the runner may still be starting its pool
    while (cluster := service.request("GET", "/v1/cluster", ops)).json().get("workers") == 0:
        assert time.monotonic() < end, service.logs()
        time.sleep(0.5)
    assert cluster.status_code == 200 and cluster.json()["workers"] >= 1
    metrics = service.request("GET", "/metrics", ops).text
    for name in ("matfarm_queue_depth", "matfarm_jobs", "matfarm_render_seconds_bucket",
                 "matfarm_worker_utilisation", "matfarm_candidates_total",
                 "matfarm_sampler_seconds_total"):
        assert name in metrics
    assert service.request("GET", "/v1/me", bob).json() == {"owner": "bob", "role": "user"}
    for workers in (2, 1):  # operators resize the runner's pool while it runs
        resp = service.request("POST", "/v1/cluster/pool", ops, json={"workers": workers})
        assert resp.status_code == 202
        end = time.monotonic() + 60
        while service.request("GET", "/v1/cluster", ops).json()["workers"] != workers:
            assert time.monotonic() < end, service.logs()
            time.sleep(0.5)
    assert service.request("POST", "/v1/cluster/pool", ops, json={"workers": 0}
                           ).status_code == 422
    service.wait(alice, job_id)
    extra = service.submit(alice, EXAMPLE, {**SMALL, "n": 2, "k": 1, "mcmc_iters": 0})
    assert service.request("POST", f"/v1/jobs/{extra}/cancel", alice).status_code == 200
    assert service.wait(alice, extra, timeout=120)["state"] == "cancelled"
    first = service.request("GET", "/v1/jobs?limit=1", alice).json()  # newest first
    assert [j["id"] for j in first["jobs"]] == [extra] and first["next_cursor"] is not None
    rest = service.request("GET", f"/v1/jobs?limit=1&cursor={first['next_cursor']}",
                           alice).json()
    assert rest["jobs"][0]["id"] == job_id
    for bad in ("../../etc/passwd", "candidates/../../x", "%2e%2e/redis/appendonly.aof",
                "renders/x.msgpack", "upload.jpg"):
        assert service.request("GET", f"/v1/jobs/{job_id}/artifacts/{bad}",
                               alice).status_code == 404, bad


def _png_header(width: int, height: int) -> bytes:
    """A PNG whose header claims ``width`` x ``height`` (a decompression bomb's shape)."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    chunk = b"IHDR" + ihdr
    body = struct.pack(">I", len(ihdr)) + chunk + struct.pack(">I", zlib.crc32(chunk))
    idat = zlib.compress(b"\x00" * 1024)
    body += struct.pack(">I", len(idat)) + b"IDAT" + idat + struct.pack(
        ">I", zlib.crc32(b"IDAT" + idat))
    return b"\x89PNG\r\n\x1a\n" + body


def test_bad_inputs_get_a_clear_4xx_and_queue_nothing(service):
    token = service.token(name="mallory")
    before = service.store.counts()
    jpeg = EXAMPLE.read_bytes()
    tiny = io.BytesIO()
    Image.new("RGB", (8, 8)).save(tiny, "PNG")
    gif = io.BytesIO()
    Image.new("RGB", (64, 64)).save(gif, "GIF")
    cases = [
        ({"image": b"this is not an image"}, {}, 400, "not a readable image"),
        ({"image": jpeg[: len(jpeg) // 2]}, {}, 400, "not a readable image"),
        ({"image": _png_header(30000, 30000)}, {}, 400, "pixels"),
        ({"image": tiny.getvalue()}, {}, 400, "at least 32x32"),
        ({"image": gif.getvalue()}, {}, 400, "format GIF"),
        ({"image": b""}, {}, 400, "empty"),
        ({"image": jpeg}, {"spec": '{"n": 0}'}, 422, "n must be"),
        ({"image": jpeg}, {"spec": '{"colour": "red"}'}, 422, "unknown field"),
        ({"image": jpeg}, {"spec": "{not json"}, 400, "not JSON"),
        ({"image": jpeg}, {"spec": '{"priority": "urgent"}'}, 422, "priority"),
        ({"image": jpeg}, {"spec": '{"n": "many"}'}, 422, "int"),
        ({"image": jpeg}, {"spec": '{"sampler": "hf", "model": "../../etc"}'}, 422, "models"),
        ({"image": jpeg}, {"spec": '{"preset": "cinema"}'}, 422, "preset"),
        ({}, {"spec": "{}"}, 422, "image"),
    ]
    for files, data, status, words in cases:
        resp = service.request("POST", "/v1/jobs", token, files=files or None, data=data)
        assert resp.status_code == status, (words, resp.status_code, resp.text)
        error = resp.json()["error"]
        assert words in error["message"], (words, error)
    big = service.request("POST", "/v1/jobs", token,
                          files={"image": b"\xff\xd8" + os.urandom(21 * 2**20)})
    assert big.status_code == 413
    assert service.store.counts() == before
    assert service.request("GET", "/v1/jobs", token).json()["jobs"] == []


def test_concurrent_jobs_all_finish_and_cancel_frees_the_pool(service):
    token = service.token(name="carol")
    long_id = service.submit(token, EXAMPLE, {**SMALL, "n": 50, "k": 50, "mcmc_iters": 200})
    ids = [service.submit(token, EXAMPLE, {**SMALL, "seed": s}) for s in (2, 3, 4)]
    service.wait(token, long_id, timeout=200, states=("running",))
    time.sleep(3)
    resp = service.request("POST", f"/v1/jobs/{long_id}/cancel", token)
    assert resp.status_code == 200
    t0 = time.monotonic()
    cancelled = service.wait(token, long_id, timeout=60)
    assert cancelled["state"] == "cancelled" and time.monotonic() - t0 < 30
    jobs = [service.wait(token, i, timeout=600) for i in ids]
    assert [j["state"] for j in jobs] == ["done"] * 3, service.logs()
    assert len({_result(service, token, j["id"])["best"]["loss"] for j in jobs}) >= 2


def test_a_killed_runner_is_resumed_to_the_same_result(service):
    token = service.token(name="dave")
    spec = {**SMALL, "n": 5, "k": 3, "mcmc_iters": 5, "seed": 21, "colour_fit": True}
    reference = service.submit(token, EXAMPLE, spec)
    assert service.wait(token, reference, timeout=600)["state"] == "done"
    job_id = service.submit(token, EXAMPLE, {**spec, "priority": "high"})
    end = time.monotonic() + 300
    while time.monotonic() < end:  # kill it in the middle of MCMC
        job = service.job(token, job_id)
        if job["progress"].get("mcmc_done", 0) >= 2:
            break
        time.sleep(0.2)
    service.kill_runner()
    assert service.job(token, job_id)["state"] == "running"
    kept = len(list((service.store.folder(job_id) / "renders").glob("*.msgpack")))
    assert kept >= 5
    service.start_runner()
    job = service.wait(token, job_id, timeout=600)
    assert job["state"] == "done" and job["attempts"] == 2, service.logs()
    resumed, uninterrupted = (_result(service, token, j) for j in (job_id, reference))
    assert strip_timings(resumed) == strip_timings(uninterrupted)
    kinds = [e["event"] for e in _events(service, token, job_id)]
    assert "resume" in kinds and kinds.count("state") == 3  # queued, running, done
    assert service.store.counters()["renders_reused"] >= kept


def test_redis_restarted_mid_job_loses_nothing(service):
    token = service.token(name="erin")
    job_id = service.submit(token, EXAMPLE, {**SMALL, "mcmc_iters": 8, "seed": 9})
    service.wait(token, job_id, timeout=300, states=("running",))
    time.sleep(2)
    service.restart_redis(down_s=3)
    job = service.wait(token, job_id, timeout=600)
    assert job["state"] == "done", service.logs()
    assert service.request("GET", "/v1/me", token).status_code == 200  # tokens survived
    events = _events(service, token, job_id)
    assert events[0]["data"]["state"] == "queued" and events[-1]["data"]["state"] == "done"
    # one mcmc event per step (C = B = 1: one proposal considered per step), none lost
    steps = [e["data"]["considered"] for e in events if e["event"] == "mcmc"]
    assert steps == list(range(1, len(steps) + 1)) and steps, steps


def test_cli_submit_status_and_token(service, tmp_path):
    env = {**service.env}
    made = subprocess.run([sys.executable, "-m", "matfarm.cli", "token", "create", "--name",
                           "frank"], capture_output=True, text=True, env=env, timeout=60)
    assert made.returncode == 0 and made.stdout.startswith("mf_")
    token = made.stdout.strip()
    spec = json.dumps({**SMALL, "n": 2, "k": 1, "mcmc_iters": 2})
    sub = subprocess.run([sys.executable, "-m", "matfarm.cli", "submit", str(EXAMPLE),
                          "--server", service.url, "--token", token, "--spec", spec,
                          "--wait"], capture_output=True, text=True, env=env, timeout=600)
    assert sub.returncode == 0, sub.stderr
    job_id = sub.stdout.splitlines()[0]
    assert '"state": "done"' in sub.stdout and "sampling" in sub.stderr
    status = subprocess.run([sys.executable, "-m", "matfarm.cli", "status", job_id,
                             "--server", service.url], capture_output=True, text=True,
                            env={**env, "MATFARM_TOKEN": token}, timeout=60)
    assert status.returncode == 0 and json.loads(status.stdout)["id"] == job_id
    bad = subprocess.run([sys.executable, "-m", "matfarm.cli", "submit", str(EXAMPLE),
                          "--server", service.url, "--token", token, "--spec", '{"k": 0}'],
                         capture_output=True, text=True, env=env, timeout=60)
    assert bad.returncode == 2 and "HTTP 422" in bad.stderr and "k must be" in bad.stderr


def test_serve_tools_start_a_local_redis_when_none_is_configured(tmp_path):
    # Its own Redis on a Unix socket under the data folder (no port that another could hold).
    env = {k: v for k, v in os.environ.items() if k != "MATFARM_REDIS_URL"}
    env["MATFARM_DATA_DIR"] = str(tmp_path)
    made = subprocess.run([sys.executable, "-m", "matfarm.cli", "token", "create", "--name",
                           "gina", "--role", "operator"], capture_output=True, text=True,
                          env=env, timeout=60)
    assert made.returncode == 0, made.stderr
    assert (tmp_path / "redis" / "appendonlydir").is_dir()  # AOF on, under the data folder
    log = (tmp_path / "redis" / "redis.log").read_text()
    assert f"accept connections at {tmp_path / 'redis' / 'redis.sock'}" in log
    assert not (tmp_path / "redis" / "redis.sock").exists()  # stopped again
    assert json.loads((tmp_path / "redis" / "matfarm.pid").read_text()) == {}

# SPDX-License-Identifier: GPL-3.0-or-later
"""Abuse of the API, in process against a real redis-server (no runner, no Blender): token
guessing is rate-limited per client address; hostile uploads, oversized and deeply nested
specs, hostile batch file names and traversal in the download routes all get a 4xx with a JSON
error and queue nothing. (test_service.py and test_batches_api.py cover the plainer cases.)"""

from __future__ import annotations

import hashlib
import json
import struct
import time
import zlib

import pytest

from matfarm.api.app import ApiSettings
from matfarm.api.batches import BatchLimits
from matfarm.api.uploads import UploadLimits
from matfarm.settings import load_settings
from tests.inprocess import api_client, needs_redis, queued, redis_store  # noqa: F401
from tests.service import ROOT

pytestmark = needs_redis
JPEG = (ROOT / "examples" / "images" / "brick_variant.jpg").read_bytes()
PROGRAM = (ROOT / "materials" / "library" / "brick" / "red_brick_running_bond.py").read_bytes()
LIMITS = ApiSettings(limits=UploadLimits(max_bytes=2**20),
                     batch_limits=BatchLimits(max_total_bytes=3 * 2**20,
                                              max_program_bytes=64 * 2**10))


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def _png(width: int, height: int, extra: bytes = b"") -> bytes:
    """A PNG whose header says ``width`` x ``height`` with a tiny (short) pixel stream."""
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", ihdr) + extra
            + _chunk(b"IDAT", zlib.compress(b"\x00" * 1024)) + _chunk(b"IEND", b""))


SVG = (b'<?xml version="1.0"?><svg xmlns="http://www.w3.org/2000/svg" width="64" height="64">'
       b'<script>alert(1)</script><rect width="64" height="64"/></svg>')
HTML = b"<html><body><script>alert(document.cookie)</script></body></html>"
TEXT_BOMB = zlib.compress(b"A" * (64 * 2**20), 9)  # 64 MiB of text in ~64 KiB
HOSTILE_IMAGES = {
    "png declaring 6000x6000 with a 1 KiB pixel stream": _png(6000, 6000),
    "png declaring 65535x65535 (Pillow's bomb limit)": _png(65535, 65535),
    "png 1 x 39M pixels (a sliver under the pixel cap)": _png(1, 39_000_000),
    "png with a zTXt text bomb": _png(64, 64, _chunk(b"zTXt", b"k\x00\x00" + TEXT_BOMB)),
    "png with an iCCP profile bomb": _png(64, 64, _chunk(b"iCCP", b"p\x00\x00" + TEXT_BOMB)),
    "jpeg cut after 1 KiB": JPEG[:1024],
    "jpeg without its end marker": JPEG[:-2],
    "jpeg header then html (polyglot)": JPEG[:20] + HTML,
    "svg with a script": SVG,
    "jpeg magic then svg": b"\xff\xd8\xff\xe0" + SVG,
    "zip (a zip bomb's envelope)": b"PK\x03\x04" + b"\x00" * 26 + zlib.compress(b"\x00" * 2**20),
    "html": HTML,
}


@pytest.fixture(scope="module")
def client(redis_store):  # noqa: F811 - the fixture imported above
    return api_client(redis_store, LIMITS)


@pytest.fixture(scope="module")
def token(redis_store):  # noqa: F811
    return {"Authorization": f"Bearer {redis_store.create_token('mallory', 'user')}"}


def _is_json_error(resp, status: int | tuple[int, ...] | None = None) -> dict:
    wanted = (status,) if isinstance(status, int) else status
    assert 400 <= resp.status_code < 500, (resp.status_code, resp.text)
    assert wanted is None or resp.status_code in wanted, (resp.status_code, resp.text)
    error = resp.json()["error"]
    assert error["code"] and error["message"], error
    return error


# -- token guessing -------------------------------------------------------------------------

def test_unknown_tokens_are_rate_limited_per_address(redis_store):  # noqa: F811
    settings = ApiSettings(auth_failures=3, auth_window_s=2)
    guesser = api_client(redis_store, settings, client=("10.1.0.1", 4000))
    neighbour = api_client(redis_store, settings, client=("10.1.0.2", 4000))
    valid = {"Authorization": f"Bearer {redis_store.create_token('gus', 'user')}"}
    for _ in range(10):  # successes are not counted
        assert guesser.get("/v1/me", headers=valid).status_code == 200
    assert redis_store.auth_blocked("10.1.0.1", 1) is None
    for i in range(3):
        resp = guesser.get("/v1/jobs", headers={"Authorization": f"Bearer mf_guess{i}"})
        assert _is_json_error(resp, 401)["code"] == "unauthorized"
        assert resp.headers["www-authenticate"] == "Bearer"
    before = queued(redis_store)
    for method, path, kw in [("GET", "/v1/me", {}), ("GET", "/v1/jobs", {}),
                             ("POST", "/v1/jobs", {"files": {"image": JPEG}}),
                             ("GET", "/v1/batches", {})]:
        resp = guesser.request(method, path, headers=valid, **kw)  # a valid token too
        assert _is_json_error(resp, 429)["code"] == "rate_limited", path
        assert 1 <= int(resp.headers["retry-after"]) <= 2
    assert _is_json_error(guesser.get("/v1/me"), 429)  # no token at all
    assert queued(redis_store) == before
    assert guesser.get("/healthz").status_code == 200  # not an authenticated route
    assert neighbour.get("/v1/me", headers=valid).status_code == 200  # per address
    digest = hashlib.sha256(b"10.1.0.1").hexdigest()
    from matfarm.jobs import keys

    assert 0 < redis_store.r.pttl(keys.auth_failures(digest)) <= 2000
    time.sleep(int(guesser.get("/v1/me").headers["retry-after"]) + 0.2)
    assert guesser.get("/v1/me", headers=valid).status_code == 200  # the window has passed
    assert redis_store.r.exists(keys.auth_failures(digest)) == 0
    assert guesser.get("/v1/me", headers={"Authorization": "Bearer x"}).status_code == 401


def test_the_limit_can_be_turned_off_and_malformed_tokens_count(redis_store):  # noqa: F811
    off = api_client(redis_store, ApiSettings(auth_failures=0), client=("10.2.0.1", 1))
    for _ in range(25):
        assert off.get("/v1/me", headers={"Authorization": "Bearer mf_nope"}).status_code == 401
    assert redis_store.auth_blocked("10.2.0.1", 1) is None  # nothing was counted
    strict = api_client(redis_store, ApiSettings(auth_failures=2, auth_window_s=30),
                        client=("10.2.0.2", 1))
    for header in ("Bearer " + "x" * 500, "Bearer \u00e9"):  # too long; not ASCII
        assert strict.get("/v1/me", headers={"Authorization": header.encode()}
                          ).status_code == 401
    assert strict.get("/v1/me", headers={"Authorization": "Basic eDp5"}).status_code == 429


def test_store_counts_failures_in_a_fixed_window(redis_store):  # noqa: F811
    assert [redis_store.auth_failure("10.3.0.1", 1) for _ in range(3)] == [1, 2, 3]
    assert redis_store.auth_blocked("10.3.0.1", 4) is None
    assert redis_store.auth_blocked("10.3.0.1", 3) == 1
    pipe = redis_store.r.pipeline()
    assert redis_store.auth_failure("10.3.0.2", 60, pipe=pipe) is None
    pipe.execute()
    assert 55 <= redis_store.auth_blocked("10.3.0.2", 1) <= 60
    time.sleep(1.1)
    assert redis_store.auth_blocked("10.3.0.1", 1) is None
    assert redis_store.auth_failure("10.3.0.1", 1) == 1  # a new window


def test_rate_limit_settings_come_from_the_environment():
    from matfarm.errors import ConfigError
    from matfarm.settings import load_settings

    assert (load_settings({}).auth_failures, load_settings({}).auth_window_s) == (20, 60)
    got = load_settings({"MATFARM_AUTH_FAILURES": "0", "MATFARM_AUTH_WINDOW_S": "5"})
    assert (got.auth_failures, got.auth_window_s) == (0, 5)
    for env in ({"MATFARM_AUTH_FAILURES": "-1"}, {"MATFARM_AUTH_WINDOW_S": "0"},
                {"MATFARM_AUTH_WINDOW_S": "soon"}):
        with pytest.raises(ConfigError):
            load_settings(env)


def test_one_owner_cannot_queue_more_than_the_limit(redis_store):  # noqa: F811
    """``MATFARM_USER_JOBS``: a submission past an owner's unfinished jobs gets 429 and queues
    nothing; repeats of an accepted idempotent request, other owners, and the owner once a job
    has ended are not held back."""
    assert load_settings({}).user_jobs == 100 and load_settings(
        {"MATFARM_USER_JOBS": "0"}).user_jobs == 0
    redis_store.user_jobs = 2
    try:
        client = api_client(redis_store)
        flood = {"Authorization": f"Bearer {redis_store.create_token('flood', 'user')}"}
        calm = {"Authorization": f"Bearer {redis_store.create_token('calm', 'user')}"}
        first = client.post("/v1/jobs", headers={**flood, "Idempotency-Key": "one"},
                            files={"image": JPEG})
        assert first.status_code == 201, first.text
        second = client.post("/v1/batches", headers=flood, data={"kind": "augment"},
                             files=[("files", ("a.py", PROGRAM))])
        assert second.status_code == 201, second.text
        before = queued(redis_store)
        for resp in (client.post("/v1/jobs", headers=flood, files={"image": JPEG}),
                     client.post("/v1/batches", headers=flood, data={"kind": "augment"},
                                 files=[("files", ("a.py", PROGRAM))])):
            error = _is_json_error(resp, 429)
            assert error["code"] == "too_many_jobs" and "limit is 2" in error["message"]
        assert queued(redis_store) == before and redis_store.unfinished("flood") == 2
        again = client.post("/v1/jobs", headers={**flood, "Idempotency-Key": "one"},
                            files={"image": JPEG})
        assert again.status_code == 200 and again.json()["id"] == first.json()["id"]
        assert client.post("/v1/jobs", headers=calm, files={"image": JPEG}).status_code == 201

        def ended(r):
            r.state = "done"
        redis_store.update(first.json()["id"], ended)
        assert redis_store.unfinished("flood") == 1
        assert client.post("/v1/jobs", headers=flood, files={"image": JPEG}).status_code == 201
        assert redis_store.unfinished("flood") == 2
    finally:
        redis_store.user_jobs = 0


# -- hostile uploads and specs --------------------------------------------------------------

@pytest.mark.parametrize("what", sorted(HOSTILE_IMAGES))
def test_hostile_images_are_refused(client, token, redis_store, what):  # noqa: F811
    before = queued(redis_store)
    resp = client.post("/v1/jobs", headers=token, files={"image": HOSTILE_IMAGES[what]})
    assert _is_json_error(resp, 400)["code"] == "invalid_image"
    batch = client.post("/v1/batches", headers=token, data={"kind": "eval"},
                        files=[("files", ("walls/a.png", HOSTILE_IMAGES[what]))])
    assert "walls/a.png" in _is_json_error(batch, 400)["message"]
    assert queued(redis_store) == before


def test_oversized_uploads_are_refused(client, token, redis_store):  # noqa: F811
    before = queued(redis_store)
    big = b"\xff\xd8\xff\xe0" + b"\x00" * 2**20
    assert _is_json_error(client.post("/v1/jobs", headers=token, files={"image": big}), 413)
    program = b"# " + b"x" * (64 * 2**10)
    resp = client.post("/v1/batches", headers=token, data={"kind": "augment"},
                       files=[("files", ("a.py", program))])
    assert "a.py: larger than" in _is_json_error(resp, 400)["message"]
    many = [("files", (f"p{i}.py", b"# " + b"x" * (60 * 2**10))) for i in range(60)]
    resp = client.post("/v1/batches", headers=token, data={"kind": "augment"}, files=many)
    assert _is_json_error(resp, 413)["code"] == "too_large"
    svg = client.post("/v1/batches", headers=token, data={"kind": "eval"},
                      files=[("files", ("a.jpg", JPEG)), ("files", ("b.svg", SVG))])
    assert "b.svg" in _is_json_error(svg, 400)["message"]
    assert queued(redis_store) == before


def _nested(depth: int, open_: str = "[", close: str = "]") -> str:
    return open_ * depth + close * depth


SPECS = {
    "1 MB of JSON": json.dumps({"prompt": "x" * 1_000_000}),
    "1.1 MiB of JSON (past the form field limit)": json.dumps({"prompt": "x" * 1_160_000}),
    "arrays nested 8000 deep": _nested(8000),
    "a field nested 7000 deep": '{"sampling": ' + _nested(7000) + "}",
    "objects nested 2000 deep": '{"a": ' * 2000 + "1" + "}" * 2000,
    "a NUL byte": '{"prompt": "a\u0000b", "n": 0}',
    "a seed past 64 bits": json.dumps({"seed": 2**80}),
    "a negative seed": json.dumps({"seed": -1}),
}


@pytest.mark.parametrize("what", sorted(SPECS))
def test_hostile_specs_are_refused(client, token, redis_store, what):  # noqa: F811
    before = queued(redis_store)
    spec = SPECS[what]
    resp = client.post("/v1/jobs", headers=token, files={"image": JPEG}, data={"spec": spec})
    _is_json_error(resp)
    batch_spec = spec if what != "a field nested 7000 deep" else (
        '{"configs": ' + _nested(30000) + "}")
    resp = client.post("/v1/batches", headers=token, data={"kind": "eval", "spec": batch_spec},
                       files=[("files", ("a.jpg", JPEG))])
    _is_json_error(resp)
    assert queued(redis_store) == before


BAD_NAMES = ["a\x00.py", "a.py\x00.jpg", "..\\a.py", "sub\\..\\..\\a.py", "a/../../b.py",
             "a//b.py", "a/./b.py", "%2e%2e/a.py", "..%2fa.py",
             "a.py.", "a.py ", "\u2024\u2024/a.py", "\uff41.py", "a\nb.py",
             "/".join("d" * 9) + ".py", "x" * 101 + ".py", ".", "~/a.py"]


@pytest.mark.parametrize("name", BAD_NAMES, ids=[ascii(n)[:40] for n in BAD_NAMES])
def test_hostile_batch_file_names_are_refused(client, token, redis_store, name):  # noqa: F811
    before = queued(redis_store)
    resp = client.post("/v1/batches", headers=token, data={"kind": "augment"},
                       files=[("files", (name, PROGRAM))])
    _is_json_error(resp, (400, 422))
    assert queued(redis_store) == before


@pytest.mark.parametrize("name", ["C:\\Users\\x\\a.py", "\\\\server\\share\\a.py"])
def test_windows_paths_keep_only_their_last_part(client, token, redis_store, name):  # noqa: F811
    resp = client.post("/v1/batches", headers=token, data={"kind": "augment"},
                       files=[("files", (name, PROGRAM))])  # the multipart parser cuts them
    assert resp.status_code == 201, resp.text
    inputs = redis_store.folder(resp.json()["id"]) / "inputs"
    assert [p.name for p in inputs.rglob("*")] == ["a.py"]
    client.post(f"/v1/batches/{resp.json()['id']}/cancel", headers=token)


# -- traversal in the download routes -------------------------------------------------------

@pytest.fixture(scope="module")
def made(client, token, redis_store):  # noqa: F811
    """A job and a batch of the caller's with output files in place, and a file beside
    them that no route may serve."""
    job = client.post("/v1/jobs", headers=token, files={"image": JPEG}).json()["id"]
    batch = client.post("/v1/batches", headers=token, data={"kind": "augment"},
                        files=[("files", ("a.py", PROGRAM))]).json()["id"]
    jfolder, bfolder = redis_store.folder(job), redis_store.folder(batch)
    (jfolder / "candidates").mkdir()
    for rel in ("best.py", "candidates/cand_000.py"):
        (jfolder / rel).write_text("# ok\n")
    (bfolder / "output" / ".renders").mkdir(parents=True)
    (bfolder / "output" / "report.md").write_text("# ok\n")
    (bfolder / "output" / ".renders" / "x").write_text("internal")
    (redis_store.artifacts / "secret.txt").write_text("secret")
    return job, batch


TRAVERSALS = ["%00", "{ok}%00", "{ok}%00.jpg", "{ok}/", "{ok}/..", "..%5C{ok}",
              "..%5C..%5Csecret.txt", "%2e%2e%2f%2e%2e%2fsecret.txt", "%2e%2e/%2e%2e/secret.txt",
              "%252e%252e%252fsecret.txt", "%2Fetc%2Fpasswd", "/etc/passwd", "//etc/passwd",
              "%5Cetc%5Cpasswd", "C:%5Cwindows%5Cwin.ini", "sub/%2e%2e/{ok}",
              "candidates/%2e%2e/%2e%2e/secret.txt", "%c0%ae%c0%ae/secret.txt",
              "%e2%80%a4%e2%80%a4/secret.txt", "{ok}%20", "~/{ok}"]


@pytest.mark.parametrize("route, ok", [("/v1/jobs/{job}/artifacts/", "best.py"),
                                       ("/v1/batches/{batch}/files/", "report.md")])
def test_download_routes_refuse_traversal(client, token, made, route, ok):
    job, batch = made
    base = route.format(job=job, batch=batch)
    served = client.get(base + ok, headers=token)
    assert served.status_code == 200 and served.text == "# ok\n"
    for name in [*TRAVERSALS, ".renders/x"]:
        resp = client.get(base + name.format(ok=ok), headers=token)
        assert _is_json_error(resp, 404)["code"] == "not_found", name
        assert "secret" not in resp.text.replace("secret.txt", "")


def test_candidates_past_999_are_listed_in_order_and_served(client, token, made,
                                                            redis_store):  # noqa: F811
    """N may be up to 10,000: ``cand_1234.jpg`` is a candidate like ``cand_007.jpg``."""
    job, _ = made
    for index in (1234, 999, 1000):
        resp = client.get(f"/v1/jobs/{job}/artifacts/candidates/cand_{index}.jpg", headers=token)
        assert _is_json_error(resp, 404)["message"].endswith("(yet)")  # allowed, not there
    jfolder = redis_store.folder(job)
    for index in (1234, 999, 1000):
        (jfolder / "candidates" / f"cand_{index}.jpg").write_bytes(JPEG)
    (jfolder / "candidates" / "cand_12.jpg").write_bytes(JPEG)  # not a candidate's name
    listed = client.get(f"/v1/jobs/{job}", headers=token).json()["artifacts"]
    cand = [n for n in listed if n.startswith("candidates/")]
    assert cand == ["candidates/cand_000.py", "candidates/cand_999.jpg",
                    "candidates/cand_1000.jpg", "candidates/cand_1234.jpg"], listed
    got = client.get(f"/v1/jobs/{job}/artifacts/candidates/cand_1234.jpg", headers=token)
    assert got.status_code == 200 and got.content == JPEG
    refused = client.get(f"/v1/jobs/{job}/artifacts/candidates/cand_12.jpg", headers=token)
    assert _is_json_error(refused, 404)["code"] == "not_found"


@pytest.mark.parametrize("bad_id", ["..%2F..%2Fsecret.txt", "%2e%2e", "{id}%00", "{ID}",
                                    "{id}%2F..%2F{id}", "{id}%20", "%00"])
def test_ids_with_traversal_are_not_found(client, token, made, bad_id):
    job, batch = made
    for route, real in (("/v1/jobs/{}/artifacts/best.py", job),
                        ("/v1/batches/{}/files/report.md", batch), ("/v1/jobs/{}", job),
                        ("/v1/batches/{}/archive", batch), ("/v1/jobs/{}/events", job)):
        name = bad_id.format(id=real, ID=real.upper())
        resp = client.get(route.format(name), headers=token)
        assert _is_json_error(resp, 404)["code"] == "not_found", (route, name)


def test_unknown_routes_and_methods_get_json_errors(client, token):
    assert _is_json_error(client.get("/v1/nothing", headers=token), 404)["code"] == "not_found"
    assert _is_json_error(client.delete("/v1/jobs", headers=token), 405)
    resp = client.post("/v1/jobs", headers={**token, "Content-Type": "multipart/form-data"},
                       content=b"--x\r\nnot a multipart body")
    _is_json_error(resp)

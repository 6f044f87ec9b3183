# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``openai`` sampler against a real local chat-completions server (no network)."""

from __future__ import annotations

import asyncio
import base64
import json
import socket
import threading
import time
from contextlib import suppress
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from matfarm.errors import ConfigError, InputError, SamplerError
from matfarm.samplers.base import SampleRequest
from matfarm.samplers.generation import GenParams, candidate_seed
from matfarm.samplers.openai_api import OpenAISampler, OpenAISettings
from matfarm.samplers.prompts import openai_messages

KEY = "sk-test-0123456789-secret"
SEED = 7
INDEX = {candidate_seed(SEED, i): i for i in range(64)}
IMAGE = b"\xff\xd8\xff\xe0 not really a jpeg"
DATA_URL = "data:image/jpeg;base64," + base64.b64encode(IMAGE).decode()
VALID = """```python
import bpy

def shader_material(material):
    material.use_nodes = True
    nodes = material.node_tree.nodes
    noise = nodes.new('ShaderNodeTexNoise')
```"""


def reply(content=VALID, status=200, headers=None, delay=0.0, body=None):
    """What the server answers: (status, headers, body bytes, delay before answering)."""
    if body is None:
        body = json.dumps({"id": "c", "object": "chat.completion", "choices": [{
            "index": 0, "message": {"role": "assistant", "content": content},
            "finish_reason": "stop"}], "usage": {"prompt_tokens": 1, "completion_tokens": 1}})
    return status, headers or {}, body.encode(), delay


class Endpoint(ThreadingHTTPServer):
    """POST /v1/chat/completions; ``answer(index, attempt, headers)`` decides each reply."""

    daemon_threads = True

    def __init__(self):
        super().__init__(("127.0.0.1", 0), Handler)
        self.lock = threading.Lock()
        self.requests, self.answered = [], []
        self.active = self.max_active = 0
        self.answer = lambda i, attempt, headers: reply()
        self.url = f"http://127.0.0.1:{self.server_port}/v1"


class Handler(BaseHTTPRequestHandler):
    def do_POST(self):
        srv = self.server
        body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        i = INDEX.get(body["seed"], -1)
        with srv.lock:
            attempt = sum(INDEX.get(b["seed"]) == i for _, _, b in srv.requests)
            srv.requests.append((self.path, self.headers, body))
            srv.active += 1
            srv.max_active = max(srv.max_active, srv.active)
        status, headers, payload, delay = srv.answer(i, attempt, self.headers)
        time.sleep(delay)
        with srv.lock:
            srv.active -= 1  # before answering, so a follow-up request never overlaps it
            srv.answered.append(i)
        self.send_response(status)
        for name, value in {**headers, "Content-Length": str(len(payload))}.items():
            self.send_header(name, value)
        self.end_headers()
        self.wfile.write(payload)

    def log_message(self, *args):
        pass


@pytest.fixture
def server():
    srv = Endpoint()
    threading.Thread(target=srv.serve_forever, args=(0.01,), daemon=True).start()
    yield srv
    srv.shutdown()
    srv.server_close()


def sampler(server, **kw):
    kw = {"base_url": server.url, "model": "m", "api_key": KEY, "backoff_s": 0.01, **kw}
    return OpenAISampler(OpenAISettings(**kw))


def request(n=3, **kw):
    return SampleRequest(image_jpeg=IMAGE, n=n, **{"seed": SEED, **kw})


def collect(s, req=None, into=None):
    """Every candidate of ``s.stream(req)`` (appended to ``into`` as they come)."""
    async def run():
        out = [] if into is None else into
        async for cand in s.stream(req or request()):
            out.append(cand)
        return out
    return asyncio.run(run())


@pytest.mark.parametrize("prompt", ["gpt", "finetuned", "zero-shot"])
def test_request_body_and_headers(server, prompt):
    params = GenParams(temperature=0.6, top_k=50, top_p=0.8, max_tokens=321)
    collect(sampler(server, prompt=prompt, params=params), request(n=2))
    (path, headers, body), _ = server.requests
    assert path == "/v1/chat/completions"
    assert headers["Authorization"] == f"Bearer {KEY}"
    assert headers["Content-Type"] == "application/json"
    assert body["messages"] == openai_messages(prompt, DATA_URL)
    roles = [m["role"] for m in body["messages"]]
    assert roles == (["system", "user"] if prompt == "gpt" else ["user"])
    image = body["messages"][-1]["content"][-1]
    assert image == {"type": "image_url", "image_url": {"url": DATA_URL}}
    assert {k: body[k] for k in ("model", "temperature", "top_p", "max_tokens", "n", "top_k")} \
        == {"model": "m", "temperature": 0.6, "top_p": 0.8, "max_tokens": 321, "n": 1,
            "top_k": 50}


def test_seeds_are_per_candidate_and_reproducible(server):
    s = sampler(server)
    first = collect(s, request(n=4))
    seeds = [b["seed"] for _, _, b in server.requests]
    collect(s, request(n=4))
    collect(s, request(n=4, seed=SEED + 1))
    again = [b["seed"] for _, _, b in server.requests]
    assert sorted(seeds) == sorted(candidate_seed(SEED, i) for i in range(4))
    assert len(set(seeds)) == 4
    assert sorted(again[4:8]) == sorted(seeds)
    assert not set(again[8:]) & set(seeds)
    assert [c.origin for c in first] == [f"openai:m#{SEED}.{i}" for i in range(4)]


@pytest.mark.parametrize(("send", "top_k", "sent"), [(True, 10, 10), (True, 0, -1),
                                                     (False, 10, None)])
def test_top_k_is_sent_only_when_asked(server, send, top_k, sent):
    collect(sampler(server, send_top_k=send, params=GenParams(top_k=top_k)), request(n=1))
    assert server.requests[0][2].get("top_k") == sent


def test_no_key_no_auth_header_and_repr_hides_the_key(server):
    collect(sampler(server, api_key=None), request(n=1))
    assert "Authorization" not in server.requests[0][1]
    settings = sampler(server).settings
    assert KEY not in repr(settings) and KEY not in str(settings)


@pytest.mark.parametrize(("change", "error"), [({"concurrency": 0}, ConfigError),
                                               ({"base_url": "ftp://h/v1"}, ConfigError),
                                               ({"prompt": "nope"}, InputError)])
def test_unusable_settings_are_refused(server, change, error):
    with pytest.raises(error):
        sampler(server, **change)


def test_candidates_come_in_index_order_whatever_the_answer_order(server):
    server.answer = lambda i, attempt, headers: reply(delay=0.05 * (5 - i))
    got = collect(sampler(server, concurrency=5), request(n=5))
    assert [c.index for c in got] == list(range(5))
    assert server.answered == [4, 3, 2, 1, 0]


def test_bad_responses_are_typed_rejections(server):
    answers = ["Here is a lovely marble material for you.",
               "```python\nimport os\n\ndef shader_material(material):\n    os.system('x')\n```",
               VALID]
    server.answer = lambda i, attempt, headers: reply(answers[i])
    got = collect(sampler(server))
    assert [c.error_kind for c in got] == ["syntax", "policy", None]
    assert [c.rejected is None for c in got] == [False, False, True]
    assert [c.response for c in got] == answers
    assert got[2].source.strip().startswith("import bpy")


def test_server_errors_are_retried(server):
    server.answer = lambda i, attempt, headers: reply(status=503) if attempt < 2 else reply()
    got = collect(sampler(server), request(n=1))
    assert got[0].rejected is None
    assert len(server.requests) == 3


def test_retry_after_replaces_the_backoff(server):
    server.answer = lambda i, attempt, headers: \
        reply(status=429, headers={"Retry-After": "0"}) if attempt == 0 else reply()
    t0 = time.monotonic()
    got = collect(sampler(server, backoff_s=20.0), request(n=1))
    assert time.monotonic() - t0 < 5 and got[0].rejected is None
    assert len(server.requests) == 2


def test_client_errors_are_not_retried_and_never_show_the_key(server):
    def answer(i, attempt, headers):
        echo = f"bad request (you sent {headers['Authorization']})"
        return reply(status=400, body=echo) if i == 1 else reply()
    server.answer = answer
    got = []
    with pytest.raises(SamplerError) as err:
        collect(sampler(server), request(n=3), into=got)
    assert [c.index for c in got] == [0]
    assert "HTTP 400" in str(err.value) and server.url in str(err.value)
    assert "bad request (you sent Bearer <redacted>)" in str(err.value)
    assert KEY not in str(err.value)
    assert sum(INDEX[b["seed"]] == 1 for _, _, b in server.requests) == 1


def test_retries_run_out(server):
    server.answer = lambda i, attempt, headers: reply(status=500, body="x" * 500)
    with pytest.raises(SamplerError, match=r"HTTP 500: 'x{200}' \(gave up after 3 attempts\)"):
        collect(sampler(server, retries=2), request(n=1))
    assert len(server.requests) == 3


def test_connection_errors_are_retried_then_fail():
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    s = OpenAISampler(OpenAISettings(base_url=f"http://127.0.0.1:{port}/v1", model="m",
                                     retries=1, backoff_s=0.01))
    with pytest.raises(SamplerError, match=f"127.0.0.1:{port}.*gave up after 2 attempts"):
        collect(s, request(n=1))


@pytest.mark.parametrize("body", ["not json", '{"choices": []}', '{"choices": [{}]}'])
def test_malformed_bodies_fail(server, body):
    server.answer = lambda i, attempt, headers: reply(body=body)
    with pytest.raises(SamplerError, match="HTTP 200"):
        collect(sampler(server), request(n=1))
    assert len(server.requests) == 1


@pytest.mark.parametrize("window", [None, 8])
def test_concurrency_is_a_hard_limit(server, window):
    server.answer = lambda i, attempt, headers: reply(delay=0.04)
    got = collect(sampler(server, concurrency=2, window=window), request(n=8))
    assert len(got) == 8 and server.max_active == 2


def test_start_skips_earlier_indices(server):
    got = collect(sampler(server), request(n=5, start=3))
    assert [c.index for c in got] == [3, 4]
    assert sorted(INDEX[b["seed"]] for _, _, b in server.requests) == [3, 4]


@pytest.mark.parametrize("how", ["aclose", "cancel"])
def test_stopping_the_stream_stops_the_requests(server, how):
    server.answer = lambda i, attempt, headers: reply(delay=0.05)
    stream = sampler(server, concurrency=2, window=8).stream(request(n=20))

    async def run():
        got = [await anext(stream), await anext(stream)]
        if how == "aclose":
            await stream.aclose()
        else:
            waiting = asyncio.create_task(anext(stream))
            await asyncio.sleep(0.01)
            waiting.cancel()
            with suppress(asyncio.CancelledError):
                await waiting
        await asyncio.sleep(0.1)
        seen = len(server.requests)
        await asyncio.sleep(0.2)
        return got, seen

    got, seen = asyncio.run(run())
    assert [c.index for c in got] == [0, 1]
    assert len(server.requests) == seen <= 2 + 2

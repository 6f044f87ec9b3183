# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``openai`` sampler against real local chat-completions servers (127.0.0.1, no network):
a generic one whose answers each test scripts, one that validates requests as strictly as the
OpenAI API does (unknown fields and, for models that want ``max_completion_tokens``,
``max_tokens`` are a 400 in OpenAI's error format), and one that takes vLLM's extensions."""

from __future__ import annotations

import asyncio
import base64
import email.utils
import json
import socket
import threading
import time
from contextlib import suppress
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import msgspec
import pytest

from matfarm.errors import ConfigError, InputError, SamplerError
from matfarm.samplers.base import SampleRequest
from matfarm.samplers.generation import GenParams, candidate_seed
from matfarm.samplers.openai_api import (
    OpenAISampler,
    OpenAISettings,
    dialect_of_listing,
    retry_after,
    wants_max_completion_tokens,
)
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
    kw = {"base_url": server.url, "model": "m", "api_key": KEY, "backoff_s": 0.01,
          "dialect": "vllm", **kw}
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


@pytest.mark.parametrize(("dialect", "top_k", "sent"), [("vllm", 10, 10), ("vllm", 0, -1),
                                                        ("openai", 10, None)])
def test_top_k_is_sent_only_in_the_vllm_dialect(server, dialect, top_k, sent):
    collect(sampler(server, dialect=dialect, params=GenParams(top_k=top_k)), request(n=1))
    assert server.requests[0][2].get("top_k") == sent


def test_a_server_without_a_model_listing_gets_the_openai_dialect(server):
    s = sampler(server, dialect="auto")  # this server answers GET /models with 501
    collect(s, request(n=1))
    assert s.dialect == "openai" and "top_k" not in server.requests[0][2]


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


# ---------------------------------------------------------------------------------------------
# Two servers that check what they are sent: one as strict as the OpenAI API, one like vLLM's.

STANDARD_FIELDS = {
    "model", "messages", "audio", "frequency_penalty", "function_call", "functions",
    "logit_bias", "logprobs", "max_completion_tokens", "max_tokens", "metadata", "modalities",
    "n", "parallel_tool_calls", "prediction", "presence_penalty", "prompt_cache_key",
    "reasoning_effort", "response_format", "safety_identifier", "seed", "service_tier", "stop",
    "store", "stream", "stream_options", "temperature", "tool_choice", "tools", "top_logprobs",
    "top_p", "user", "verbosity", "web_search_options"}
"""The request fields of OpenAI's chat-completions API; anything else is refused."""
OFFICIAL_MODELS = {"gpt-4o-mini": False, "gpt-5-mini": True, "o4-mini": True}
"""The strict server's models, and whether each refuses ``max_tokens``."""
VLLM_EXTENSIONS = {"top_k", "min_p", "ignore_eos", "min_tokens", "repetition_penalty",
                   "skip_special_tokens", "spaces_between_special_tokens", "use_beam_search"}


def openai_error(status, message, kind="invalid_request_error", param=None, code=None):
    return status, {}, json.dumps({"error": {"message": message, "type": kind, "param": param,
                                             "code": code}}).encode(), 0.0


class Checked(ThreadingHTTPServer):
    """A chat-completions server that validates each request, then ``answer``s it."""

    daemon_threads = True
    owner = "system"

    def __init__(self):
        super().__init__(("127.0.0.1", 0), CheckedHandler)
        self.lock = threading.Lock()
        self.posts, self.gets, self.times = [], [], []
        self.answer = lambda body, n: reply()
        self.url = f"http://127.0.0.1:{self.server_port}/v1"

    def models(self):
        return {"object": "list", "data": [{"id": m, "object": "model", "created": 0,
                                            "owned_by": self.owner} for m in self.known()]}


class StrictOpenAI(Checked):
    """What api.openai.com does with a request (as far as these tests need)."""

    def known(self):
        return list(OFFICIAL_MODELS)

    def validate(self, body):
        unknown = sorted(set(body) - STANDARD_FIELDS)
        if unknown:
            return openai_error(400, f"Unrecognized request argument supplied: {unknown[0]}")
        if body.get("model") not in OFFICIAL_MODELS:
            return openai_error(404, f"The model `{body.get('model')}` does not exist or you do"
                                " not have access to it.", param=None, code="model_not_found")
        if "max_tokens" in body and OFFICIAL_MODELS[body["model"]]:
            return openai_error(400, "Unsupported parameter: 'max_tokens' is not supported with"
                                " this model. Use 'max_completion_tokens' instead.",
                                param="max_tokens", code="unsupported_parameter")
        if not isinstance(body.get("seed", 0), int) or not 0 <= body.get("temperature", 1) <= 2:
            return openai_error(400, "Invalid value in the request")
        return None


class VLLMLike(Checked):
    """A vLLM server: its extensions are sampling parameters, ``owned_by`` is ``vllm``."""

    owner = "vllm"

    def known(self):
        return ["served"]

    def validate(self, body):
        unknown = sorted(set(body) - STANDARD_FIELDS - VLLM_EXTENSIONS)
        if unknown:
            return openai_error(400, f"unknown field {unknown[0]}", kind="BadRequestError")
        top_k = body.get("top_k", -1)
        if not isinstance(top_k, int) or top_k == 0 or top_k < -1:
            return openai_error(400, f"top_k must be -1 (disable) or at least 1, got {top_k}.",
                                kind="BadRequestError")
        return None


class CheckedHandler(BaseHTTPRequestHandler):
    def _send(self, status, headers, payload):
        self.send_response(status)
        for name, value in {"Content-Type": "application/json", **headers,
                            "Content-Length": str(len(payload))}.items():
            self.send_header(name, value)
        self.end_headers()
        self.wfile.write(payload)

    def _authorised(self):
        if self.headers.get("Authorization") == f"Bearer {KEY}":
            return True
        self._send(*openai_error(401, "Incorrect API key provided.", code="invalid_api_key")[:3])
        return False

    def do_GET(self):  # noqa: N802
        self.server.gets.append(self.path)
        if self.path != "/v1/models":
            return self._send(404, {}, b"{}")
        if self._authorised():
            self._send(200, {}, json.dumps(self.server.models()).encode())

    def do_POST(self):  # noqa: N802
        srv = self.server
        try:
            body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
        except ValueError:
            return self._send(*openai_error(400, "We could not parse the JSON body")[:3])
        if not self._authorised():
            return None
        with srv.lock:
            srv.posts.append(body)
            srv.times.append(time.monotonic())
            n = len(srv.posts)
        refused = srv.validate(body)
        status, headers, payload, _ = refused or srv.answer(body, n)
        self._send(status, headers, payload)

    def log_message(self, *args):
        pass


def _serve(srv):
    threading.Thread(target=srv.serve_forever, args=(0.01,), daemon=True).start()
    return srv


@pytest.fixture
def strict():
    srv = _serve(StrictOpenAI())
    yield srv
    srv.shutdown()
    srv.server_close()


@pytest.fixture
def vllm_server():
    srv = _serve(VLLMLike())
    yield srv
    srv.shutdown()
    srv.server_close()


def on(srv, model, **kw):
    kw = {"base_url": srv.url, "model": model, "api_key": KEY, "backoff_s": 0.01, **kw}
    return OpenAISampler(OpenAISettings(**kw))


@pytest.mark.parametrize(("model", "cap"), [("gpt-4o-mini", "max_tokens"),
                                            ("gpt-5-mini", "max_completion_tokens"),
                                            ("o4-mini", "max_completion_tokens")])
def test_the_strict_openai_server_takes_what_the_auto_dialect_sends(strict, model, cap):
    s = on(strict, model, params=GenParams(top_k=10, max_tokens=300))
    got = collect(s, request(n=2))
    assert [c.rejected for c in got] == [None, None] and s.dialect == "openai"
    assert strict.gets == ["/v1/models"]  # asked who owns the model, once
    for body in strict.posts:
        assert set(body) <= STANDARD_FIELDS and "top_k" not in body
        assert body[cap] == 300 and len({"max_tokens", "max_completion_tokens"} & set(body)) == 1
        assert body["seed"] in INDEX and body["n"] == 1


def test_the_strict_server_refuses_the_vllm_dialect_in_openai_s_words(strict):
    with pytest.raises(SamplerError) as err:
        collect(on(strict, "gpt-4o-mini", dialect="vllm"), request(n=1))
    assert "HTTP 400: 'Unrecognized request argument supplied: ignore_eos'" in str(err.value)
    assert len(strict.posts) == 1 and not strict.gets  # a 400 is not retried; no probe asked


def test_the_strict_server_refuses_max_tokens_where_the_model_wants_the_other_cap(strict):
    s = on(strict, "gpt-5-mini", dialect="openai")
    body = {**s._body(request(n=1), s.dialect), "seed": 1}
    body["max_tokens"] = body.pop("max_completion_tokens")
    assert strict.validate(body)[0] == 400  # the control: the server does check this


def test_the_official_host_needs_no_probe_and_always_gets_max_completion_tokens():
    s = OpenAISampler(OpenAISettings(base_url="https://api.openai.com/v1", model="gpt-4o-mini"))
    body = s._body(request(n=1), s.dialect)
    assert s.dialect == "openai" and body["max_completion_tokens"] == 2048
    assert "max_tokens" not in body and "top_k" not in body


def test_the_vllm_server_is_recognised_and_gets_its_extensions(vllm_server):
    s = on(vllm_server, "served", params=GenParams(top_k=0, max_tokens=64))
    collect(s, request(n=2))
    collect(s, request(n=1))
    assert vllm_server.gets == ["/v1/models"] and s.dialect == "vllm"
    for body in vllm_server.posts:
        assert (body["top_k"], body["ignore_eos"], body["max_tokens"]) == (-1, False, 64)
        assert "max_completion_tokens" not in body


def test_an_unreachable_server_is_asked_again_next_time(vllm_server):
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    s = on(vllm_server, "served", base_url=f"http://127.0.0.1:{port}/v1", retries=0)
    with pytest.raises(SamplerError, match="gave up after 1 attempts"):
        collect(s, request(n=1))
    assert s.dialect is None  # not decided by a server that did not answer
    s.url = vllm_server.url + "/chat/completions"  # the server is up now
    s.settings = msgspec.structs.replace(s.settings, base_url=vllm_server.url)
    collect(s, request(n=1))
    assert s.dialect == "vllm" and vllm_server.posts[0]["top_k"] == 10


def test_a_chosen_dialect_is_not_second_guessed(vllm_server):
    s = on(vllm_server, "served", dialect="openai")
    collect(s, request(n=1))
    assert not vllm_server.gets and "top_k" not in vllm_server.posts[0]


def test_the_openai_dialect_refuses_ignore_eos(strict, vllm_server):
    with pytest.raises(ConfigError, match="ignore_eos"):
        on(strict, "gpt-4o-mini", dialect="openai", params=GenParams(ignore_eos=True))
    with pytest.raises(ConfigError, match="ignore_eos"):  # found out by asking the server
        collect(on(strict, "gpt-4o-mini", params=GenParams(ignore_eos=True)), request(n=1))
    assert not strict.posts
    collect(on(vllm_server, "served", params=GenParams(ignore_eos=True)), request(n=1))
    assert vllm_server.posts[0]["ignore_eos"] is True


def test_a_wrong_key_is_a_clear_error_that_does_not_show_it(strict):
    with pytest.raises(SamplerError, match="HTTP 401: 'Incorrect API key provided.'"):
        collect(on(strict, "gpt-4o-mini", api_key="sk-wrong", dialect="openai"), request(n=1))


@pytest.mark.parametrize("header", [{"Retry-After": "1"}, {"retry-after-ms": "1000"}])
def test_429_waits_as_long_as_retry_after_says(strict, header):
    def answer(body, n):
        if n > 1:
            return reply()
        status, _, payload, delay = openai_error(429, "Rate limit reached for gpt-4o-mini.",
                                                 kind="requests", code="rate_limit_exceeded")
        return status, header, payload, delay
    strict.answer = answer
    got = collect(on(strict, "gpt-4o-mini", backoff_s=0.0), request(n=1))
    assert got[0].rejected is None and len(strict.posts) == 2
    assert strict.times[1] - strict.times[0] >= 0.95  # the server's delay, not the backoff's 0


def test_retry_after_forms():
    assert retry_after("3") == 3.0 and retry_after(" 0 ") == 0.0
    assert retry_after(None, "1500") == 1.5 and retry_after("9", "250") == 0.25
    soon = email.utils.formatdate(time.time() + 30, usegmt=True)
    assert 25 < retry_after(soon) <= 30
    assert retry_after(email.utils.formatdate(time.time() - 30, usegmt=True)) == 0.0
    assert retry_after("soon") is None and retry_after(None) is None


@pytest.mark.parametrize(("url", "model", "wants"), [
    ("http://h/v1", "gpt-4o-mini", False), ("http://h/v1", "gpt-4o", False),
    ("http://h/v1", "gpt-4-turbo", False), ("http://h/v1", "llava-next-8b", False),
    ("http://h/v1", "gpt-4.1-mini", True), ("http://h/v1", "o3-mini", True),
    ("http://h/v1", "o1", True), ("http://h/v1", "gpt-5", True), ("http://h/v1", "GPT-5.1", True),
    ("http://h/v1", "openai/gpt-5-mini", True), ("http://h/v1", "omni-1", False),
    ("https://api.openai.com/v1", "gpt-4o-mini", True)])
def test_which_models_want_max_completion_tokens(url, model, wants):
    assert wants_max_completion_tokens(url, model) is wants


@pytest.mark.parametrize(("listing", "dialect"), [
    ({"data": [{"id": "m", "owned_by": "vllm"}]}, "vllm"),
    ({"data": [{"id": "m", "owned_by": "sglang"}]}, "vllm"),
    ({"data": [{"id": "m", "owned_by": "system"}, {"id": "x", "owned_by": "vllm"}]}, "openai"),
    ({"data": [{"id": "base", "owned_by": "vllm"}, {"id": "lora", "owned_by": "vllm"}]}, "vllm"),
    ({"data": [{"id": "a", "owned_by": "vllm"}, {"id": "b", "owned_by": "openai"}]}, None),
    ({"data": [{"id": "m"}]}, None), ({"data": []}, None), ({"error": "x"}, None)])
def test_the_model_listing_names_the_dialect(listing, dialect):
    assert dialect_of_listing(json.dumps(listing).encode(), "m") == dialect
    assert dialect_of_listing(b"<html>", "m") is None

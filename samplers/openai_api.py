# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``openai`` sampler: candidates from an OpenAI-compatible chat-completions endpoint.

One request per candidate (``n=1``, seeded with ``candidate_seed(seed, i)``), so candidate
``i`` depends only on the job's seed, ``i`` and the image, as far as the server honours seeds.
Requests run on a per-stream pool of ``concurrency`` threads (stdlib ``http.client``: no
proxies from the environment, no redirects), at most ``window`` candidates ahead of the one the
consumer waits for; candidates are yielded in index order whatever order the answers come in.
Connection errors, timeouts, HTTP 429 and 5xx are retried with exponential backoff (an integer
``Retry-After`` on 429/503 replaces the computed delay); anything else is a
:class:`~matfarm.errors.SamplerError` naming the endpoint, the status and the start of the body.
The API key is sent only as a bearer header: it never appears in messages, logs or ``repr``.

Closing the stream (``aclose`` or cancelling its consumer) cancels every candidate not yet
sent and drops the answers of those in flight; no request is started after that.
"""

from __future__ import annotations

import asyncio
import base64
import http.client
import logging
import urllib.parse
from collections.abc import AsyncIterator, Iterable
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import msgspec

from matfarm.errors import ConfigError, SamplerError
from matfarm.samplers.base import Candidate, SampleRequest
from matfarm.samplers.extract import screen
from matfarm.samplers.generation import GenParams, candidate_seed
from matfarm.samplers.prompts import check_prompt, openai_messages

log = logging.getLogger(__name__)

BACKOFF_CAP_S = 30.0
"""Longest wait between two attempts (also caps ``Retry-After``)."""
SNIPPET = 200
"""Characters of a response body quoted in an error message."""


class OpenAISettings(msgspec.Struct, frozen=True, kw_only=True):
    """Where and how the ``openai`` sampler asks."""

    base_url: str
    """API root including the version, e.g. ``http://host:8000/v1`` (``/chat/completions`` is
    appended)."""
    model: str
    """Model name as the server knows it (also in each candidate's origin)."""
    api_key: str | None = None
    """Sent as ``Authorization: Bearer``; ``None``: no header."""
    prompt: str = "gpt"
    """A name from :data:`~matfarm.samplers.prompts.PROMPTS`."""
    params: GenParams = GenParams()
    """Sampling parameters."""
    send_top_k: bool = True
    """Send ``top_k`` (a vLLM/SGLang extension; ``0`` is sent as ``-1``, off). Set it to false
    for api.openai.com, which rejects unknown fields."""
    concurrency: int = 8
    """Requests in flight at most."""
    timeout_s: float = 300.0
    """Socket timeout of one attempt (connect, and each read), seconds."""
    retries: int = 4
    """Further attempts after a retryable failure (so ``retries + 1`` attempts at most)."""
    backoff_s: float = 1.0
    """Wait before the first retry, seconds; doubles each time, capped at 30 s."""
    window: int | None = None
    """Candidates requested ahead of the one the consumer waits for (requested, not yet
    yielded); ``None``: ``concurrency``. Bounds both the reorder buffer and the requests
    wasted when the consumer stops."""

    def __repr__(self) -> str:
        fields = {f: getattr(self, f) for f in self.__struct_fields__}
        if self.api_key is not None:
            fields["api_key"] = "<redacted>"
        return f"OpenAISettings({', '.join(f'{k}={v!r}' for k, v in fields.items())})"

    def check(self) -> OpenAISettings:
        """Raise ConfigError (InputError for the prompt or params) for unusable values."""
        scheme = urllib.parse.urlsplit(self.base_url).scheme
        rules = [(scheme in ("http", "https"), "base_url must be an http(s) URL"),
                 (bool(self.model), "model must be set"),
                 (self.concurrency >= 1, "concurrency must be at least 1"),
                 (self.timeout_s > 0, "timeout_s must be positive"),
                 (self.retries >= 0, "retries must be 0 or more"),
                 (self.backoff_s >= 0, "backoff_s must be 0 or more"),
                 (self.window is None or self.window >= 1, "window must be at least 1")]
        for ok, message in rules:
            if not ok:
                raise ConfigError(f"openai sampler: {message}")
        check_prompt(self.prompt)
        self.params.check()
        return self


class _Message(msgspec.Struct):
    content: str | None = None


class _Choice(msgspec.Struct):
    message: _Message
    finish_reason: str | None = None


class _Completion(msgspec.Struct):
    choices: list[_Choice]


class OpenAISampler:
    """See the module docstring."""

    name = "openai"

    def __init__(self, settings: OpenAISettings) -> None:
        self.settings = settings.check()
        self.url = settings.base_url.rstrip("/") + "/chat/completions"
        self._headers = {"Content-Type": "application/json", "Accept": "application/json"}
        if settings.api_key:
            self._headers["Authorization"] = f"Bearer {settings.api_key}"

    async def stream(self, request: SampleRequest) -> AsyncIterator[Candidate]:
        """Candidates ``request.start`` .. ``request.n - 1``, in index order."""
        s = self.settings
        window = s.window or s.concurrency
        base = self._body(request)
        pool = ThreadPoolExecutor(max_workers=s.concurrency, thread_name_prefix="openai")
        tasks: dict[int, asyncio.Task[Candidate]] = {}
        issued = request.start

        def fill(stop: int) -> None:
            nonlocal issued
            for j in range(issued, min(stop, request.n)):
                tasks[j] = asyncio.create_task(self._candidate(pool, base, request.seed, j))
            issued = max(issued, min(stop, request.n))

        try:
            fill(request.start + window)
            for i in range(request.start, request.n):
                cand = await tasks[i]
                del tasks[i]
                fill(i + 1 + window)
                yield cand
        finally:
            _drop(tasks.values())
            pool.shutdown(wait=False, cancel_futures=True)

    def _body(self, request: SampleRequest) -> dict[str, Any]:
        """The request body shared by every candidate of ``request`` (all but the seed)."""
        s, p = self.settings, self.settings.params
        image = "data:image/jpeg;base64," + base64.b64encode(request.image_jpeg).decode("ascii")
        body: dict[str, Any] = {"model": s.model, "messages": openai_messages(s.prompt, image),
                                "temperature": p.temperature, "top_p": p.top_p,
                                "max_tokens": p.max_tokens, "n": 1}
        if s.send_top_k:
            body["top_k"] = p.top_k or -1
        if p.ignore_eos:
            body["ignore_eos"] = True
        return body

    async def _candidate(self, pool: ThreadPoolExecutor, base: dict[str, Any], seed: int,
                         i: int) -> Candidate:
        """Candidate ``i``: one completion, screened."""
        raw = await self._complete(pool, msgspec.json.encode({**base, "seed": candidate_seed(
            seed, i)}))
        try:
            choice = msgspec.json.decode(raw, type=_Completion).choices[0]
        except (msgspec.DecodeError, IndexError) as err:
            raise SamplerError(f"{self.url}: HTTP 200 with an unusable body ({err}):"
                               f" {self._snippet(raw)}") from err
        return screen(i, choice.message.content or "", origin=f"openai:{self.settings.model}"
                      f"#{seed}.{i}", finish=choice.finish_reason)

    async def _complete(self, pool: ThreadPoolExecutor, body: bytes) -> bytes:
        """The body of a 2xx answer to ``body``, after retries; SamplerError if none came."""
        loop, attempts = asyncio.get_running_loop(), self.settings.retries + 1
        for attempt in range(1, attempts + 1):
            try:
                status, retry_after, raw = await loop.run_in_executor(pool, self._post, body)
            except (OSError, http.client.HTTPException) as err:
                why, detail, wait = type(err).__name__, str(err), None
            else:
                if 200 <= status < 300:
                    return raw
                why, detail = f"HTTP {status}", self._snippet(raw)
                if status != 429 and status < 500:
                    raise SamplerError(f"{self.url}: {why}: {detail}")
                wait = _seconds(retry_after) if status in (429, 503) else None
            if attempt == attempts:
                break
            if wait is None:
                wait = self.settings.backoff_s * 2 ** (attempt - 1)
            delay = min(BACKOFF_CAP_S, wait)
            log.warning("%s: %s; retry %d of %d in %.2f s", self.url, why, attempt,
                        attempts - 1, delay)
            await asyncio.sleep(delay)
        raise SamplerError(f"{self.url}: {why}: {detail} (gave up after {attempts} attempts)")

    def _post(self, body: bytes) -> tuple[int, str | None, bytes]:
        """One blocking POST: status, ``Retry-After`` and body (runs on a pool thread)."""
        parts = urllib.parse.urlsplit(self.url)
        https = parts.scheme == "https"
        kind = http.client.HTTPSConnection if https else http.client.HTTPConnection
        conn = kind(parts.hostname or "", parts.port, timeout=self.settings.timeout_s)
        try:
            conn.request("POST", parts.path + (f"?{parts.query}" if parts.query else ""), body,
                         self._headers)
            resp = conn.getresponse()
            return resp.status, resp.getheader("Retry-After"), resp.read()
        finally:
            conn.close()

    def _snippet(self, raw: bytes) -> str:
        """The start of a response body for an error message, the API key blanked out."""
        text = raw.decode("utf-8", "replace")
        if self.settings.api_key:
            text = text.replace(self.settings.api_key, "<redacted>")
        return repr(text[:SNIPPET])


def _seconds(value: str | None) -> float | None:
    """An integer ``Retry-After`` in seconds; ``None`` when absent or in another form."""
    try:
        return float(max(0, int(value))) if value is not None else None
    except ValueError:
        return None


def _drop(tasks: Iterable[asyncio.Task[Any]]) -> None:
    """Cancel ``tasks``, retrieving the errors of those already finished (no stray warnings)."""
    for task in tasks:
        if task.done() and not task.cancelled():
            task.exception()
        task.cancel()

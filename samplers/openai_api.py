# SPDX-License-Identifier: GPL-3.0-or-later
"""The ``openai`` sampler: candidates from an OpenAI-compatible chat-completions endpoint.

One request per candidate (``n=1``, seeded with ``candidate_seed(seed, i)``), so candidate
``i`` depends only on the job's seed, ``i`` and the image, as far as the server honours seeds.
Requests run on a per-stream pool of ``concurrency`` threads (stdlib ``http.client``: no
proxies from the environment, no redirects), at most ``window`` candidates ahead of the one the
consumer waits for; candidates are yielded in index order whatever order the answers come in.
Connection errors, timeouts, HTTP 429 and 5xx are retried with exponential backoff; on 429 and
503 the server's ``Retry-After`` (seconds or an HTTP date; ``retry-after-ms`` too) replaces the
computed delay, up to :data:`RETRY_AFTER_CAP_S`. Anything else is a
:class:`~matfarm.errors.SamplerError` naming the endpoint, the status and the server's message
(OpenAI's ``{"error": {"message": ...}}``) or the start of the body. The API key is sent only as
a bearer header: it never appears in messages, logs or ``repr``.

Servers differ in what a request may hold, so the body follows the endpoint's *dialect*:

* ``openai`` (api.openai.com and look-alikes, which refuse unknown fields with 400): the
  standard fields only: ``model``, ``messages``, ``temperature``, ``top_p``, ``n``, ``seed``
  and the token cap, as ``max_completion_tokens`` on api.openai.com and for models that refuse
  ``max_tokens`` (o-series, ``gpt-4.1``, ``gpt-4.5``, ``gpt-5`` and later), ``max_tokens``
  otherwise. There is no top-k: the preset's ``top_k`` is not sent (logged once), and
  ``ignore_eos`` is refused.
* ``vllm`` (vLLM and SGLang servers): ``max_tokens`` plus their sampling extensions
  ``top_k`` (``0`` sent as ``-1``, off) and ``ignore_eos``.
* ``auto`` (the default): ``openai`` for api.openai.com; otherwise the first stream asks the
  server's ``GET /models`` who owns the model (``owned_by``: vLLM says ``vllm``, SGLang
  ``sglang``) and picks ``vllm`` for those, ``openai`` for anything else or when the listing
  cannot be had.

Closing the stream (``aclose`` or cancelling its consumer) cancels every candidate not yet
sent and drops the answers of those in flight; no request is started after that.
"""

from __future__ import annotations

import asyncio
import base64
import email.utils
import http.client
import json
import logging
import re
import time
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
"""Longest computed wait between two attempts."""
RETRY_AFTER_CAP_S = 120.0
"""Longest wait a server's ``Retry-After`` can ask for."""
DIALECTS = ("auto", "openai", "vllm")
OFFICIAL_HOSTS = ("api.openai.com",)
"""Hosts that are the OpenAI API itself (``auto`` asks them nothing)."""
VLLM_OWNERS = ("vllm", "sglang")
"""``owned_by`` values of the models that vLLM and SGLang servers list."""
_CAP_FIELD_MODELS = re.compile(r"(?:o\d+|gpt-4\.[15]|gpt-(?:[5-9]|\d{2,}))(?:$|[-.:@])")
"""Model names (after any ``provider/``) that want ``max_completion_tokens``."""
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
    dialect: str = "auto"
    """``openai``, ``vllm`` or ``auto`` (see the module docstring)."""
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
                 (self.window is None or self.window >= 1, "window must be at least 1"),
                 (self.dialect in DIALECTS, f"dialect must be one of {', '.join(DIALECTS)}")]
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


class _Listed(msgspec.Struct):
    id: str = ""
    owned_by: str | None = None


class _Models(msgspec.Struct):
    data: list[_Listed] = []


def wants_max_completion_tokens(base_url: str, model: str) -> bool:
    """Whether an ``openai``-dialect request caps tokens with ``max_completion_tokens``: always
    on api.openai.com (where ``max_tokens`` is deprecated), and for the models that refuse
    ``max_tokens`` wherever they are served."""
    if urllib.parse.urlsplit(base_url).hostname in OFFICIAL_HOSTS:
        return True
    return _CAP_FIELD_MODELS.match(model.rsplit("/", 1)[-1].lower()) is not None


def dialect_of_listing(raw: bytes, model: str) -> str | None:
    """The dialect a ``GET /models`` body implies for ``model`` (``None``: it does not say).

    The owner of ``model``'s entry decides, else (a served name not listed, say an adapter)
    the owner every entry shares."""
    try:
        listed = msgspec.json.decode(raw, type=_Models).data
    except (msgspec.DecodeError, msgspec.ValidationError):
        return None
    owners = {m.owned_by for m in listed if m.id == model} or {m.owned_by for m in listed}
    if len(owners) != 1 or None in owners:
        return None
    return "vllm" if owners.pop() in VLLM_OWNERS else "openai"


class OpenAISampler:
    """See the module docstring."""

    name = "openai"

    def __init__(self, settings: OpenAISettings) -> None:
        self.settings = settings.check()
        self.url = settings.base_url.rstrip("/") + "/chat/completions"
        self._headers = {"Content-Type": "application/json", "Accept": "application/json"}
        if settings.api_key:
            self._headers["Authorization"] = f"Bearer {settings.api_key}"
        self.dialect: str | None = None
        """The dialect in use, once known (``settings.dialect`` unless that is ``auto``)."""
        if settings.dialect != "auto":
            self.dialect = settings.dialect
        elif urllib.parse.urlsplit(settings.base_url).hostname in OFFICIAL_HOSTS:
            self.dialect = "openai"
        if self.dialect is not None:
            self._check_dialect(self.dialect)
        self._warned_top_k = False

    def _check_dialect(self, dialect: str) -> None:
        if dialect == "openai" and self.settings.params.ignore_eos:
            raise ConfigError(f"{self.url}: the openai dialect has no ignore_eos (a vLLM/SGLang"
                              " extension); set MATFARM_OPENAI_DIALECT=vllm for such a server")

    def probe_dialect(self) -> tuple[str, bool]:
        """(the dialect ``GET /models`` implies, whether that is the server's answer); blocking.

        ``openai`` when the answer names no owner, and also, for now only, when the server
        could not be reached (the next stream asks again)."""
        url = self.settings.base_url.rstrip("/") + "/models"
        try:
            status, _, raw = self._request("GET", url, None)
        except (OSError, http.client.HTTPException) as err:
            log.warning("%s: %s: %s; using the openai dialect for this stream", url,
                        type(err).__name__, err)
            return "openai", False
        found = dialect_of_listing(raw, self.settings.model) if status == 200 else None
        if found is None:
            log.warning("%s: HTTP %d names no owner of %s; using the openai dialect (standard"
                        " fields only; MATFARM_OPENAI_DIALECT chooses)", url, status,
                        self.settings.model)
            return "openai", True
        log.info("%s: %s is served by a %s-style server", url, self.settings.model, found)
        return found, True

    async def stream(self, request: SampleRequest) -> AsyncIterator[Candidate]:
        """Candidates ``request.start`` .. ``request.n - 1``, in index order."""
        s = self.settings
        window = s.window or s.concurrency
        pool = ThreadPoolExecutor(max_workers=s.concurrency, thread_name_prefix="openai")
        tasks: dict[int, asyncio.Task[Candidate]] = {}
        try:
            dialect = self.dialect
            if dialect is None:
                dialect, answered = await asyncio.get_running_loop().run_in_executor(
                    pool, self.probe_dialect)
                self._check_dialect(dialect)
                if answered:
                    self.dialect = dialect
            base = self._body(request, dialect)
            issued = request.start

            def fill(stop: int) -> None:
                nonlocal issued
                for j in range(issued, min(stop, request.n)):
                    tasks[j] = asyncio.create_task(self._candidate(pool, base, request.seed, j))
                issued = max(issued, min(stop, request.n))

            fill(request.start + window)
            for i in range(request.start, request.n):
                cand = await tasks[i]
                del tasks[i]
                fill(i + 1 + window)
                yield cand
        finally:
            _drop(tasks.values())
            pool.shutdown(wait=False, cancel_futures=True)

    def _body(self, request: SampleRequest, dialect: str) -> dict[str, Any]:
        """The request body shared by every candidate of ``request`` (all but the seed), in
        ``dialect``."""
        s, p = self.settings, self.settings.params
        image = "data:image/jpeg;base64," + base64.b64encode(request.image_jpeg).decode("ascii")
        body: dict[str, Any] = {"model": s.model, "messages": openai_messages(s.prompt, image),
                                "temperature": p.temperature, "top_p": p.top_p, "n": 1}
        if dialect == "vllm":
            body.update(max_tokens=p.max_tokens, top_k=p.top_k or -1, ignore_eos=p.ignore_eos)
            return body
        cap = "max_completion_tokens" if wants_max_completion_tokens(s.base_url, s.model) \
            else "max_tokens"
        body[cap] = p.max_tokens
        if p.top_k and not self._warned_top_k:
            self._warned_top_k = True
            log.info("%s: the openai dialect has no top_k; sampling with temperature %g and"
                     " top_p %g only", self.url, p.temperature, p.top_p)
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
                status, retry_after, raw = await loop.run_in_executor(
                    pool, self._request, "POST", self.url, body)
            except (OSError, http.client.HTTPException) as err:
                why, detail, wait = type(err).__name__, str(err), None
            else:
                if 200 <= status < 300:
                    return raw
                why, detail = f"HTTP {status}", self._detail(raw)
                if status != 429 and status < 500:
                    raise SamplerError(f"{self.url}: {why}: {detail}")
                wait = retry_after if status in (429, 503) else None
            if attempt == attempts:
                break
            if wait is None:
                delay = min(BACKOFF_CAP_S, self.settings.backoff_s * 2 ** (attempt - 1))
            else:
                delay = min(RETRY_AFTER_CAP_S, wait)
            log.warning("%s: %s; retry %d of %d in %.2f s", self.url, why, attempt,
                        attempts - 1, delay)
            await asyncio.sleep(delay)
        raise SamplerError(f"{self.url}: {why}: {detail} (gave up after {attempts} attempts)")

    def _request(self, method: str, url: str, body: bytes | None,
                 ) -> tuple[int, float | None, bytes]:
        """One blocking request: status, the ``Retry-After`` delay (seconds, if the answer
        gives one) and body (runs on a pool thread)."""
        parts = urllib.parse.urlsplit(url)
        https = parts.scheme == "https"
        kind = http.client.HTTPSConnection if https else http.client.HTTPConnection
        conn = kind(parts.hostname or "", parts.port, timeout=self.settings.timeout_s)
        headers = self._headers if body is not None else {
            k: v for k, v in self._headers.items() if k != "Content-Type"}
        try:
            conn.request(method, parts.path + (f"?{parts.query}" if parts.query else ""), body,
                         headers)
            resp = conn.getresponse()
            return resp.status, retry_after(resp.getheader("Retry-After"),
                                            resp.getheader("retry-after-ms")), resp.read()
        finally:
            conn.close()

    def _detail(self, raw: bytes) -> str:
        """What an error answer says: OpenAI's ``error.message`` (and ``param``) if it is in
        that format, else the start of the body."""
        try:
            error = json.loads(raw)["error"]
            message = f"{error['message']}" + (f" (param {error['param']})"
                                               if error.get("param") else "")
        except (ValueError, KeyError, TypeError):
            return self._snippet(raw)
        return self._snippet(message.encode())

    def _snippet(self, raw: bytes) -> str:
        """The start of a response body for an error message, the API key blanked out."""
        text = raw.decode("utf-8", "replace")
        if self.settings.api_key:
            text = text.replace(self.settings.api_key, "<redacted>")
        return repr(text[:SNIPPET])


def retry_after(value: str | None, ms: str | None = None) -> float | None:
    """The delay a 429/503 asks for: ``retry-after-ms``, else ``Retry-After`` in seconds or as
    an HTTP date; ``None`` when absent or unreadable."""
    try:
        if ms is not None:
            return max(0.0, float(ms) / 1000)
    except ValueError:
        pass
    if value is None:
        return None
    try:
        return max(0.0, float(int(value.strip())))
    except ValueError:
        pass
    try:
        when = email.utils.parsedate_to_datetime(value)
    except (TypeError, ValueError):
        return None
    return max(0.0, when.timestamp() - time.time())


def _drop(tasks: Iterable[asyncio.Task[Any]]) -> None:
    """Cancel ``tasks``, retrieving the errors of those already finished (no stray warnings)."""
    for task in tasks:
        if task.done() and not task.cancelled():
            task.exception()
        task.cancel()

# SPDX-License-Identifier: GPL-3.0-or-later
"""A small client for the matfarm job API (``/v1``), on the standard library only.

Every failure is a :class:`ServerError` whose message a person can act on; the token is
never part of a message or of this object's ``repr``.
"""

from __future__ import annotations

import json
import urllib.error
import urllib.parse
import urllib.request
import uuid

TIMEOUT_S = 30.0


class ServerError(Exception):
    """A request that did not succeed: ``status`` is the HTTP status (0: no answer)."""

    def __init__(self, message: str, status: int = 0, code: str = "") -> None:
        super().__init__(message)
        self.status, self.code = status, code


def check_url(url: str) -> str:
    """``url`` without a trailing slash; ServerError unless it is an http(s) URL."""
    url = url.strip().rstrip("/")
    parts = urllib.parse.urlsplit(url)
    if parts.scheme not in ("http", "https") or not parts.netloc:
        raise ServerError(f"the server URL must look like http://host:port, not {url!r}")
    return url


def _message(status: int, body: bytes) -> tuple[str, str]:
    """The API's ``{"error": {"code", "message"}}``, or the start of whatever came."""
    try:
        err = json.loads(body)["error"]
        return str(err.get("code", "")), str(err.get("message", ""))
    except (ValueError, KeyError, TypeError):
        return "", body[:200].decode("utf-8", "replace").strip()


def _explain(status: int, code: str, message: str) -> str:
    if status == 401:
        return "the server refused the token (401): set a valid token in the matfarm " \
               "preferences"
    if status == 403:
        return f"the token may not do this (403): {message}"
    if status == 413:
        return f"the server refused the upload as too large (413): {message}"
    if status == 429:
        return f"too many requests (429): {message}"
    return f"the server answered {status}{f' ({code})' if code else ''}: {message}"


class Client:
    """One matfarm server, as one token sees it."""

    def __init__(self, url: str, token: str, timeout: float = TIMEOUT_S) -> None:
        self.url = check_url(url)
        self._token = token.strip()
        self.timeout = timeout

    def __repr__(self) -> str:
        return f"Client({self.url!r})"

    def request(self, method: str, path: str, body: bytes | None = None,
                content_type: str | None = None) -> bytes:
        """The body of a successful answer; ServerError otherwise."""
        headers = {"Accept": "application/json"}
        if self._token:
            headers["Authorization"] = f"Bearer {self._token}"
        if content_type:
            headers["Content-Type"] = content_type
        req = urllib.request.Request(self.url + path, data=body, method=method,
                                     headers=headers)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout) as res:  # noqa: S310
                return res.read()
        except urllib.error.HTTPError as err:
            code, message = _message(err.code, err.read())
            raise ServerError(_explain(err.code, code, message), err.code, code) from None
        except (urllib.error.URLError, OSError) as err:
            reason = getattr(err, "reason", err)
            raise ServerError(f"cannot reach the matfarm server at {self.url}: {reason}"
                              ) from None

    def _json(self, method: str, path: str, body: bytes | None = None,
              content_type: str | None = None) -> dict:
        data = self.request(method, path, body, content_type)
        try:
            return json.loads(data)
        except ValueError:
            raise ServerError(f"the server at {self.url} did not answer JSON: is it a "
                              "matfarm server?") from None

    def me(self) -> dict:
        """``{"owner", "role"}`` of the token."""
        return self._json("GET", "/v1/me")

    def submit(self, image: bytes, filename: str, spec: dict) -> dict:
        """A new job for ``image`` (its JSON)."""
        boundary = uuid.uuid4().hex
        safe = filename.replace('"', "_").replace("\r", "_").replace("\n", "_") or "photo"
        kind = "image/png" if safe.lower().endswith(".png") else "image/jpeg"
        parts = [
            f"--{boundary}\r\nContent-Disposition: form-data; name=\"spec\"\r\n"
            f"Content-Type: application/json\r\n\r\n{json.dumps(spec)}\r\n".encode(),
            f"--{boundary}\r\nContent-Disposition: form-data; name=\"image\"; "
            f"filename=\"{safe}\"\r\nContent-Type: {kind}\r\n\r\n".encode(),
            image, f"\r\n--{boundary}--\r\n".encode()]
        return self._json("POST", "/v1/jobs", b"".join(parts),
                          f"multipart/form-data; boundary={boundary}")

    def job(self, job_id: str) -> dict:
        """The job's JSON (state, progress, summary, artifacts)."""
        return self._json("GET", f"/v1/jobs/{urllib.parse.quote(job_id, safe='')}")

    def cancel(self, job_id: str) -> dict:
        """Ask the server to cancel the job."""
        return self._json("POST", f"/v1/jobs/{urllib.parse.quote(job_id, safe='')}/cancel")

    def artifact(self, job_id: str, name: str) -> bytes:
        """One output file of the job."""
        return self.request("GET", f"/v1/jobs/{urllib.parse.quote(job_id, safe='')}"
                                   f"/artifacts/{urllib.parse.quote(name)}")

# SPDX-License-Identifier: GPL-3.0-or-later
"""The API's refusals: :class:`ApiError` and the body every 4xx/5xx has (docs/api.md)."""

from __future__ import annotations

from matfarm.errors import MatfarmError


class ApiError(MatfarmError):
    """An error with its HTTP status and code, sent as JSON (its own handler, found before
    the one for every other :class:`MatfarmError`)."""

    def __init__(self, status: int, code: str, message: str,
                 headers: dict[str, str] | None = None) -> None:
        super().__init__(message)
        self.status, self.code, self.message = status, code, message
        self.headers = headers


ERROR_SCHEMA = {"type": "object", "required": ["error"], "properties": {"error": {
    "type": "object", "required": ["code", "message"],
    "properties": {"code": {"type": "string"}, "message": {"type": "string"}}}}}
"""Every 4xx/5xx body (docs/api.md), as OpenAPI declares it."""
ERROR_RESPONSES = {
    "4XX": {"description": "Refused; the body says why",
            "content": {"application/json": {"schema": ERROR_SCHEMA}}},
    "5XX": {"description": "Failed or not ready",
            "content": {"application/json": {"schema": ERROR_SCHEMA}}}}
"""The answers besides its own that every route declares (each router's ``responses``)."""

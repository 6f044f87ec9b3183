# SPDX-License-Identifier: GPL-3.0-or-later
"""The HTTP API (FastAPI): jobs, progress events, artifacts, cluster, health and metrics.

The contract is docs/api.md; OpenAPI is served at ``/openapi.json``. Every route but
``/healthz``, ``/readyz`` and the static UI needs a bearer token; users see only their own
jobs (another user's job is a 404, as a missing one is), ``/v1/cluster*`` and ``/metrics``
need the operator role. A client address that presents too many unknown tokens gets 429 on
every authenticated route until its window ends. Uploads are checked (size, format, pixel
count, integrity) and specs validated before anything is stored, so bad input gets a 4xx and
queues nothing.

This module assembles the app (``create_app``) and turns errors into the API's error body.
The parts: ``deps`` (settings, the shared :class:`Context`, the auth dependencies),
``schemas`` (request bodies, their checks, a job's view), ``errors`` (:class:`ApiError`, the
error body's schema), ``routes/`` (one module per resource) and ``metrics``.
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from fastapi.staticfiles import StaticFiles
from starlette.exceptions import HTTPException as StarletteHTTPException

from matfarm.api import metrics
from matfarm.api.deps import ApiSettings, Context
from matfarm.api.errors import ApiError
from matfarm.api.routes import batches, cluster, health, jobs, ui
from matfarm.api.routes.ui import STATIC
from matfarm.errors import MatfarmError
from matfarm.jobs.store import JobStore

__all__ = ["ApiError", "ApiSettings", "Context", "create_app"]

ROUTERS = (jobs.router, batches.router, cluster.router, health.router, metrics.router,
           ui.router)
"""Every route, in the order FastAPI tries them and OpenAPI lists them."""


def _json_error(status: int, code: str, message: str,
                headers: dict[str, str] | None = None) -> Any:
    return JSONResponse({"error": {"code": code, "message": message}}, status_code=status,
                        headers=headers)


def create_app(store: JobStore, settings: ApiSettings | None = None) -> Any:
    """The FastAPI application over ``store``."""
    app = FastAPI(title="matfarm", version="1", openapi_url="/openapi.json",
                  description="Photo to editable Blender material, on a render farm.")
    app.state.ctx = Context(store, settings or ApiSettings())
    app.add_exception_handler(ApiError, lambda r, e: _json_error(e.status, e.code, e.message,
                                                                 e.headers))
    app.add_exception_handler(MatfarmError, lambda r, e: _json_error(400, "invalid", str(e)))
    app.add_exception_handler(RequestValidationError, _validation_error)
    app.add_exception_handler(StarletteHTTPException, _http_error)
    for router in ROUTERS:
        app.include_router(router)
    app.mount("/ui", StaticFiles(directory=str(STATIC)), name="ui")
    return app


def _http_error(request: Request, err: StarletteHTTPException) -> Any:
    """Starlette's own refusals (no such route, wrong method, a malformed multipart body) in
    the API's error format."""
    code = {404: "not_found", 405: "method_not_allowed"}.get(err.status_code, "invalid")
    return _json_error(err.status_code, code, str(err.detail), getattr(err, "headers", None))


def _validation_error(request: Request, err: RequestValidationError) -> Any:
    first = err.errors()[0] if err.errors() else {}
    where = ".".join(str(x) for x in first.get("loc", ()))
    return _json_error(422, "invalid", f"{where}: {first.get('msg', 'invalid request')}")

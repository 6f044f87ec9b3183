# SPDX-License-Identifier: GPL-3.0-or-later
"""The HTTP API (FastAPI): jobs, progress events, artifacts, cluster, health and metrics.

The contract is docs/api.md; OpenAPI is served at ``/openapi.json``. Every route but
``/healthz``, ``/readyz`` and the static UI needs a bearer token; users see only their own
jobs (another user's job is a 404, as a missing one is), ``/v1/cluster*`` and ``/metrics``
need the operator role. A client address that presents too many unknown tokens gets 429 on
every authenticated route until its window ends. Uploads are checked (size, format, pixel
count, integrity) and specs validated before anything is stored, so bad input gets a 4xx and
queues nothing.
"""

from __future__ import annotations

import asyncio
import errno
import json
import math
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import msgspec
from fastapi import APIRouter, Depends, FastAPI, File, Form, Header, Request, UploadFile
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer
from fastapi.staticfiles import StaticFiles
from starlette.exceptions import HTTPException as StarletteHTTPException

from matfarm.api.batches import (
    BatchLimits,
    check_files,
    output_file,
    output_names,
    write_archive,
)
from matfarm.api.runner import artifact_names
from matfarm.api.uploads import UploadLimits, check_image
from matfarm.errors import InputError, MatfarmError
from matfarm.jobs.batches import KINDS, batch_spec, job_specs, with_job_specs
from matfarm.jobs.counters import RENDER_BUCKETS
from matfarm.jobs.keys import PRIORITIES
from matfarm.jobs.models import JobSpec
from matfarm.jobs.outputs import downloadable
from matfarm.jobs.store import (
    STATES,
    TERMINAL,
    JobLimitError,
    JobRecord,
    JobStore,
)

STATIC = Path(__file__).parent / "static"
MAX_SPEC_BYTES = 16384


@dataclass(frozen=True)
class ApiSettings:
    """How the API checks what it is given."""

    limits: UploadLimits = UploadLimits()
    batch_limits: BatchLimits = BatchLimits()
    models_dir: str | None = None
    """Folder whose subfolders are the models jobs may name (``model`` is a name, not a
    path)."""
    runner_stale_s: float = 15.0
    auth_failures: int = 20
    """Unknown tokens one client address may present per window before it gets 429 on every
    authenticated route until the window ends (0: no limit)."""
    auth_window_s: int = 60
    """That window (seconds), opened by the address's first unknown token."""


class ApiError(MatfarmError):
    """An error with its HTTP status and code, sent as JSON (its own handler, found before
    the one for every other :class:`MatfarmError`)."""

    def __init__(self, status: int, code: str, message: str,
                 headers: dict[str, str] | None = None) -> None:
        super().__init__(message)
        self.status, self.code, self.message = status, code, message
        self.headers = headers


class SpecIn(JobSpec, frozen=True, kw_only=True, forbid_unknown_fields=True):
    """A job spec as the API takes it (JobSpec plus the queue priority)."""

    priority: str = "normal"


def _decode(raw: bytes, kind: Any) -> Any:
    """JSON of ``kind``; nesting too deep for the decoder is a DecodeError like bad JSON."""
    try:
        return msgspec.json.decode(raw, type=kind)
    except RecursionError as err:
        raise msgspec.DecodeError("nested too deeply") from err


def _unknown_field(raw: Any, value: Any, where: str = "") -> str | None:
    """The first field of ``raw`` (decoded JSON) that ``value`` (the struct it was converted
    to) has no place for, as a dotted path; None when every field has one."""
    pairs: list[tuple[str, Any, Any]] = []
    if isinstance(value, msgspec.Struct) and isinstance(raw, dict):
        for key, sub in raw.items():
            if key not in value.__struct_fields__:
                return f"{where}{key}"
            pairs.append((f"{where}{key}.", sub, getattr(value, key)))
    elif isinstance(value, list | tuple) and isinstance(raw, list):
        pairs = [(f"{where}{i}.", r, v) for i, (r, v) in enumerate(zip(raw, value, strict=False))]
    for path, sub_raw, sub_value in pairs:
        found = _unknown_field(sub_raw, sub_value, path)
        if found is not None:
            return found
    return None


def _check_seed(spec: Any) -> None:
    """A spec's seed is one numpy and torch take (0 .. 2**63 - 1): a 422 otherwise."""
    seed = getattr(spec, "seed", 0)
    if isinstance(seed, int) and not 0 <= seed < 2**63:
        raise ApiError(422, "invalid_spec", "seed must be 0 .. 2**63 - 1")


def _cursor(cursor: float | None) -> float | None:
    """A page cursor (a creation time): finite, or a 422."""
    if cursor is not None and not math.isfinite(cursor):
        raise ApiError(422, "invalid", "cursor must be a finite number (a next_cursor)")
    return cursor


def _view(rec: JobRecord, c: Context) -> dict[str, Any]:
    out = msgspec.to_builtins(rec)
    out.pop("image", None)
    folder = c.store.folder(rec.id)
    if rec.kind == "run":
        out["artifacts"] = artifact_names(folder) if folder.is_dir() else []
    else:
        out["outputs"] = output_names(folder / "output",
                                      c.settings.batch_limits.max_outputs_listed)
    return out


class Context:
    """What every route needs: the store, the settings, and the checks they share."""

    def __init__(self, store: JobStore, settings: ApiSettings) -> None:
        self.store, self.settings = store, settings

    def own(self, job_id: str, who: tuple[str, str]) -> JobRecord:
        """The job, if ``who`` may see it (a 404 otherwise, also for others' jobs)."""
        try:
            self.store.folder(job_id)  # only a server-made id can name a job
            rec = self.store.get(job_id)
        except InputError:
            rec = None
        if rec is None or (rec.owner != who[0] and who[1] != "operator"):
            raise ApiError(404, "not_found", f"no job {job_id}")
        return rec

    def spec_from(self, text: str | None) -> tuple[JobSpec, str]:
        """A checked spec and priority from the form field."""
        raw = (text or "{}").encode()
        if len(raw) > MAX_SPEC_BYTES:
            raise ApiError(413, "too_large", "the spec is too large")
        try:
            given = _decode(raw, SpecIn)
        except msgspec.ValidationError as err:
            raise ApiError(422, "invalid_spec", f"spec: {err}") from err
        except msgspec.DecodeError as err:
            raise ApiError(400, "invalid_spec", f"spec is not JSON: {err}") from err
        if given.priority not in PRIORITIES:
            raise ApiError(422, "invalid_spec",
                           f"priority must be one of {', '.join(PRIORITIES)}")
        spec = JobSpec(**{f: getattr(given, f) for f in JobSpec.__struct_fields__})
        if spec.sampler != "library":
            spec = msgspec.structs.replace(spec, model=self.model_path(spec.model),
                                           adapter=self.model_path(spec.adapter))
        try:
            spec.check()
        except InputError as err:
            raise ApiError(422, "invalid_spec", str(err)) from err
        _check_seed(spec)
        return spec, given.priority

    async def stored(self, create: Any, *args: Any) -> tuple[JobRecord, bool]:
        """Run a store ``create`` off the event loop; a full artifact disk is a 507 (and
        nothing is queued)."""
        try:
            return await asyncio.to_thread(create, *args)
        except JobLimitError as err:
            raise ApiError(429, "too_many_jobs", str(err)) from err
        except OSError as err:
            if err.errno not in (errno.ENOSPC, errno.EDQUOT):
                raise
            raise ApiError(507, "disk_full", "the server's artifact disk is full; try again"
                           " later") from err

    def batch_spec_from(self, kind: str, text: str | None) -> Any:
        """A checked batch spec (models resolved to the server's folders) from the form."""
        if kind not in KINDS:
            raise ApiError(422, "invalid_spec", f"kind must be one of {', '.join(KINDS)}")
        raw = (text or "{}").encode()
        if len(raw) > MAX_SPEC_BYTES * 4:
            raise ApiError(413, "too_large", "the spec is too large")
        try:
            given = _decode(raw, Any)
        except msgspec.DecodeError as err:
            raise ApiError(400, "invalid_spec", f"spec is not JSON: {err}") from err
        if not isinstance(given, dict):
            raise ApiError(422, "invalid_spec", "spec must be a JSON object")
        try:
            spec = batch_spec(kind, given)
        except InputError as err:
            raise ApiError(422, "invalid_spec", str(err)) from err
        unknown = _unknown_field(given, spec)
        if unknown is not None:
            raise ApiError(422, "invalid_spec", f"{kind} spec: unknown field {unknown!r}")
        for s in (spec, *job_specs(kind, spec)):
            _check_seed(s)
        specs = [msgspec.structs.replace(s, model=self.model_path(s.model),
                                         adapter=self.model_path(s.adapter))
                 if s.sampler != "library" else s for s in job_specs(kind, spec)]
        return with_job_specs(kind, spec, specs)

    def model_path(self, name: str | None) -> str | None:
        """The server's folder for a model name (never a path from the request)."""
        if name is None:
            return None
        if not self.settings.models_dir:
            raise ApiError(422, "invalid_spec", "this server serves no models"
                           " (MATFARM_MODELS_DIR is not set)")
        if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}", name) or ".." in name:
            raise ApiError(422, "invalid_spec", "a model is named by its folder name under"
                           " the server's models folder, not by a path")
        path = Path(self.settings.models_dir) / name
        if not path.is_dir():
            raise ApiError(422, "invalid_spec", f"no model named {name!r} on this server")
        return str(path)

    def cluster_state(self) -> dict[str, Any]:
        """Live runners, workers, utilisation, queue depth and jobs by state."""
        store = self.store
        runners = [r for r in store.runners()
                   if time.time() - r.get("time", 0) < self.settings.runner_stale_s]
        workers = sum(r["workers"] for r in runners)
        busy = sum(r["busy"] for r in runners)
        return {"runners": runners, "workers": workers, "busy": busy,
                "utilisation": busy / workers if workers else 0.0,
                "isolation": sorted({r.get("isolation") or "unknown" for r in runners}),
                "desired_workers": store.pool_target(), "queue_depth": store.queue_depth(),
                "jobs_by_state": store.counts()}

    async def events(self, job_id: str, cursor: str) -> Any:
        """Server-sent events from ``cursor`` until the job has ended."""
        while True:
            found = await asyncio.to_thread(self.store.events, job_id, cursor, 2000)
            for eid, stage, data in found:
                cursor = eid
                yield f"id: {eid}\nevent: {stage}\ndata: {json.dumps(data)}\n\n"
                if stage == "state" and data.get("state") in TERMINAL:
                    return
            if not found:
                rec = self.store.get(job_id)
                if rec is None or rec.state in TERMINAL:
                    return
                yield ": keep-alive\n\n"


ERROR_SCHEMA = {"type": "object", "required": ["error"], "properties": {"error": {
    "type": "object", "required": ["code", "message"],
    "properties": {"code": {"type": "string"}, "message": {"type": "string"}}}}}
"""Every 4xx/5xx body (docs/api.md), as OpenAPI declares it."""
router = APIRouter(responses={
    "4XX": {"description": "Refused; the body says why",
            "content": {"application/json": {"schema": ERROR_SCHEMA}}},
    "5XX": {"description": "Failed or not ready",
            "content": {"application/json": {"schema": ERROR_SCHEMA}}}})


def ctx(request: Request) -> Context:
    """The app's context (a FastAPI dependency)."""
    return request.app.state.ctx


BEARER = HTTPBearer(auto_error=False, scheme_name="token",
                    description="An API token (`matfarm token create`)")


def caller(request: Request,
           credentials: HTTPAuthorizationCredentials | None = Depends(BEARER)
           ) -> tuple[str, str]:
    """(owner, role) of the bearer token; 401 without a valid one, 429 while the client's
    address has presented too many unknown tokens (valid ones included)."""
    c = ctx(request)
    client = request.client.host if request.client else "unknown"
    wait = c.store.auth_blocked(client, c.settings.auth_failures)
    if wait is not None:
        raise ApiError(429, "rate_limited", "too many unknown API tokens from this address;"
                       f" try again in {wait} s", headers={"Retry-After": str(wait)})
    if credentials is None:
        raise ApiError(401, "unauthorized", "an API token is needed (Authorization:"
                       " Bearer <token>)", headers={"WWW-Authenticate": "Bearer"})
    found = c.store.lookup_token(credentials.credentials.strip())
    if found is None:
        if c.settings.auth_failures > 0:
            c.store.auth_failure(client, c.settings.auth_window_s)
        raise ApiError(401, "unauthorized", "unknown API token",
                       headers={"WWW-Authenticate": "Bearer"})
    return found


def operator(who: tuple[str, str] = Depends(caller)) -> tuple[str, str]:
    """The caller, who must be an operator (403 otherwise)."""
    if who[1] != "operator":
        raise ApiError(403, "forbidden", "this needs an operator token")
    return who


@router.post("/v1/jobs", status_code=201, summary="Submit an image")
async def create_job(image: UploadFile = File(...), spec: str | None = Form(default=None),
                     idempotency_key: str | None = Header(default=None),
                     c: Context = Depends(ctx), who: tuple[str, str] = Depends(caller)) -> Any:
    job_spec, priority = c.spec_from(spec)
    data = await image.read(c.settings.limits.max_bytes + 1)
    try:
        suffix = check_image(data, c.settings.limits)
    except InputError as err:
        status = 413 if "larger than" in str(err) else 400
        raise ApiError(status, "invalid_image", str(err)) from err
    if idempotency_key is not None and len(idempotency_key) > 200:
        raise ApiError(400, "invalid", "Idempotency-Key is longer than 200 characters")
    rec, created = await c.stored(c.store.create, who[0], job_spec, priority, data, suffix,
                                  idempotency_key)
    return JSONResponse(_view(rec, c), status_code=201 if created else 200)


@router.get("/v1/jobs", summary="List your jobs")
def list_jobs(state: str | None = None, limit: int = 50, cursor: float | None = None,
              all: bool = False, c: Context = Depends(ctx),
              who: tuple[str, str] = Depends(caller)) -> Any:
    if not 1 <= limit <= 500:
        raise ApiError(422, "invalid", "limit must be 1..500")
    if state is not None and state not in STATES:
        raise ApiError(422, "invalid", f"state must be one of {', '.join(STATES)}")
    owner = None if (all and who[1] == "operator") else who[0]
    recs, nxt = c.store.list(owner, state, limit, _cursor(cursor))
    return {"jobs": [_view(r, c) for r in recs], "next_cursor": nxt}


@router.get("/v1/jobs/{job_id}", summary="One job")
def get_job(job_id: str, c: Context = Depends(ctx),
            who: tuple[str, str] = Depends(caller)) -> Any:
    return _view(c.own(job_id, who), c)


@router.post("/v1/jobs/{job_id}/cancel", summary="Cancel a job")
def cancel_job(job_id: str, c: Context = Depends(ctx),
               who: tuple[str, str] = Depends(caller)) -> Any:
    rec = c.own(job_id, who)
    if rec.state not in TERMINAL:
        rec = c.store.request_cancel(job_id)
    return _view(rec, c)


@router.get("/v1/jobs/{job_id}/events", summary="Progress as server-sent events")
def job_events(job_id: str, after: str | None = None,
               last_event_id: str | None = Header(default=None), c: Context = Depends(ctx),
               who: tuple[str, str] = Depends(caller)) -> Any:
    c.own(job_id, who)
    start = last_event_id or after or "0"
    if not re.fullmatch(r"[0-9]{1,19}(-[0-9]{1,19})?", start) or \
            max(int(p) for p in start.split("-")) >= 2**64:
        raise ApiError(422, "invalid", "after / Last-Event-ID must be an event id")
    return StreamingResponse(c.events(job_id, start), media_type="text/event-stream",
                             headers={"Cache-Control": "no-cache"})


@router.get("/v1/jobs/{job_id}/artifacts/{name:path}", summary="Download an output file")
def artifact(job_id: str, name: str, c: Context = Depends(ctx),
             who: tuple[str, str] = Depends(caller)) -> Any:
    c.own(job_id, who)
    if not downloadable(name):
        raise ApiError(404, "not_found", f"no artifact {name!r}")
    folder = c.store.folder(job_id).resolve()
    path = (folder / name).resolve()
    if folder not in path.parents or not path.is_file():
        raise ApiError(404, "not_found", f"no artifact {name!r} (yet)")
    return FileResponse(path, filename=path.name)


@router.post("/v1/batches", status_code=201, summary="Submit a batch (eval, library, augment)")
async def create_batch(kind: str = Form(...), files: list[UploadFile] = File(...),
                       spec: str | None = Form(default=None),
                       priority: str = Form(default="normal"),
                       idempotency_key: str | None = Header(default=None),
                       c: Context = Depends(ctx),
                       who: tuple[str, str] = Depends(caller)) -> Any:
    batch = c.batch_spec_from(kind, spec)
    if priority not in PRIORITIES:
        raise ApiError(422, "invalid", f"priority must be one of {', '.join(PRIORITIES)}")
    if idempotency_key is not None and len(idempotency_key) > 200:
        raise ApiError(400, "invalid", "Idempotency-Key is longer than 200 characters")
    limits = c.settings.batch_limits
    if len(files) > limits.max_files:
        raise ApiError(413, "too_large", f"at most {limits.max_files} files per batch")
    uploaded, total = [], 0
    for f in files:
        data = await f.read(limits.max_total_bytes - total + 1)
        total += len(data)
        if total > limits.max_total_bytes:
            raise ApiError(413, "too_large", f"the files are larger than"
                           f" {limits.max_total_bytes} bytes together")
        uploaded.append((f.filename, data))
    try:
        checked = await asyncio.to_thread(check_files, kind, uploaded, c.settings.limits,
                                          limits)
    except InputError as err:
        raise ApiError(400, "invalid_input", str(err)) from err
    rec, created = await c.stored(c.store.create_batch, who[0], kind,
                                  msgspec.to_builtins(batch), priority, checked, idempotency_key)
    return JSONResponse(_view(rec, c), status_code=201 if created else 200)


@router.get("/v1/batches", summary="List your batches")
def list_batches(limit: int = 50, cursor: float | None = None, c: Context = Depends(ctx),
                 who: tuple[str, str] = Depends(caller)) -> Any:
    if not 1 <= limit <= 500:
        raise ApiError(422, "invalid", "limit must be 1..500")
    recs, nxt = c.store.list(who[0], None, limit, _cursor(cursor))
    return {"batches": [_view(r, c) for r in recs if r.kind != "run"],
            "next_cursor": nxt}


def _own_batch(c: Context, batch_id: str, who: tuple[str, str]) -> JobRecord:
    rec = c.own(batch_id, who)
    if rec.kind == "run":
        raise ApiError(404, "not_found", f"no batch {batch_id}")
    return rec


@router.get("/v1/batches/{batch_id}", summary="One batch")
def get_batch(batch_id: str, c: Context = Depends(ctx),
              who: tuple[str, str] = Depends(caller)) -> Any:
    return _view(_own_batch(c, batch_id, who), c)


@router.post("/v1/batches/{batch_id}/cancel", summary="Cancel a batch")
def cancel_batch(batch_id: str, c: Context = Depends(ctx),
                 who: tuple[str, str] = Depends(caller)) -> Any:
    rec = _own_batch(c, batch_id, who)
    if rec.state not in TERMINAL:
        rec = c.store.request_cancel(batch_id)
    return _view(rec, c)


@router.get("/v1/batches/{batch_id}/files/{name:path}", summary="Download one output file")
def batch_file(batch_id: str, name: str, c: Context = Depends(ctx),
               who: tuple[str, str] = Depends(caller)) -> Any:
    _own_batch(c, batch_id, who)
    path = None if "\x00" in name or "\\" in name else output_file(
        c.store.folder(batch_id) / "output", name)
    if path is None:
        raise ApiError(404, "not_found", f"no output {name!r} (yet)")
    return FileResponse(path, filename=path.name)


@router.get("/v1/batches/{batch_id}/archive", summary="Download every output as a zip")
async def batch_archive(batch_id: str, c: Context = Depends(ctx),
                        who: tuple[str, str] = Depends(caller)) -> Any:
    from starlette.background import BackgroundTask

    _own_batch(c, batch_id, who)
    folder = c.store.folder(batch_id)
    target = folder / f".archive-{time.time_ns()}.zip"
    await asyncio.to_thread(write_archive, folder / "output", target)
    return FileResponse(target, filename=f"matfarm-{batch_id}.zip",
                        media_type="application/zip",
                        background=BackgroundTask(target.unlink, missing_ok=True))


@router.get("/v1/me", summary="Who the token belongs to")
def me(who: tuple[str, str] = Depends(caller)) -> Any:
    return {"owner": who[0], "role": who[1]}


@router.get("/v1/cluster", summary="Workers, load and queue (operators)")
def cluster(c: Context = Depends(ctx), who: tuple[str, str] = Depends(operator)) -> Any:
    return c.cluster_state()


@router.post("/v1/cluster/pool", status_code=202, summary="Resize the render pool")
async def resize(request: Request, c: Context = Depends(ctx),
                 who: tuple[str, str] = Depends(operator)) -> Any:
    try:
        workers = msgspec.json.decode(await request.body(), type=dict[str, int])["workers"]
    except (msgspec.DecodeError, msgspec.ValidationError, KeyError) as err:
        raise ApiError(422, "invalid", 'expected {"workers": N}') from err
    if not 1 <= workers <= 1024:
        raise ApiError(422, "invalid", "workers must be 1..1024")
    c.store.set_pool_target(workers)
    return {"desired_workers": workers}


class AutoscaleIn(msgspec.Struct, kw_only=True, forbid_unknown_fields=True):
    """``PUT /v1/cluster/autoscale``: a pool's bounds (and, optionally, its pace)."""

    pool: str = "render"
    min: int
    max: int
    enabled: bool = True
    up_cooldown_s: float | None = None
    down_cooldown_s: float | None = None
    idle_s: float | None = None
    target_wait_s: float | None = None


def _autoscale_view(pool: str, cfg: Any) -> dict[str, Any]:
    from dataclasses import asdict

    out = asdict(cfg)
    return {"pool": pool, "min": out.pop("min_workers"), "max": out.pop("max_workers"), **out}


@router.get("/v1/cluster/autoscale", summary="A pool's autoscaling bounds (operators)")
def get_autoscale(pool: str = "render", c: Context = Depends(ctx),
                  who: tuple[str, str] = Depends(operator)) -> Any:
    from matfarm.cluster.autoscale import POOLS, AutoscaleConfig

    if pool not in POOLS:
        raise ApiError(404, "not_found", f"no pool {pool!r} (pools: {', '.join(POOLS)})")
    return _autoscale_view(pool, c.store.autoscale(pool) or AutoscaleConfig())


@router.put("/v1/cluster/autoscale", summary="Set a pool's autoscaling bounds (operators)")
async def put_autoscale(request: Request, c: Context = Depends(ctx),
                        who: tuple[str, str] = Depends(operator)) -> Any:
    from matfarm.cluster.autoscale import AutoscaleConfig

    try:
        given = msgspec.json.decode(await request.body(), type=AutoscaleIn)
    except (msgspec.DecodeError, msgspec.ValidationError) as err:
        raise ApiError(422, "invalid", f'expected {{"pool", "min", "max", "enabled"}}: {err}'
                       ) from err
    pace = {f: getattr(given, f) for f in ("up_cooldown_s", "down_cooldown_s", "idle_s",
                                           "target_wait_s") if getattr(given, f) is not None}
    cfg = AutoscaleConfig(min_workers=given.min, max_workers=given.max, enabled=given.enabled,
                          **pace)
    try:
        c.store.set_autoscale(given.pool, cfg)
    except InputError as err:
        raise ApiError(422, "invalid", str(err)) from err
    return _autoscale_view(given.pool, cfg)


@router.get("/healthz", include_in_schema=False)
def healthz() -> Any:
    return {"ok": True}


@router.get("/readyz", include_in_schema=False)
def readyz(c: Context = Depends(ctx)) -> Any:
    try:
        c.store.r.ping()
    except Exception as err:
        raise ApiError(503, "not_ready", f"redis: {err}") from err
    runners = c.cluster_state()["runners"]
    if not runners:
        raise ApiError(503, "not_ready", "no live runner")
    return {"ok": True, "runners": len(runners),
            "isolation": {r["id"]: r.get("isolation") or "unknown" for r in runners}}


@router.get("/metrics", summary="Prometheus metrics (operators)")
def metrics(c: Context = Depends(ctx), who: tuple[str, str] = Depends(operator)) -> Any:
    return Response(_prometheus(c.cluster_state(), c.store.counters()),
                    media_type="text/plain; version=0.0.4")


@router.get("/", include_in_schema=False)
def index() -> Any:
    return FileResponse(STATIC / "index.html")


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


def _prometheus(state: dict[str, Any], counters: dict[str, float]) -> str:
    lines = ["# HELP matfarm_queue_depth Jobs waiting for a runner.",
             "# TYPE matfarm_queue_depth gauge"]
    lines += [f'matfarm_queue_depth{{priority="{p}"}} {n}'
              for p, n in state["queue_depth"].items()]
    lines += ["# HELP matfarm_jobs Jobs by state.", "# TYPE matfarm_jobs gauge"]
    lines += [f'matfarm_jobs{{state="{s}"}} {n}' for s, n in state["jobs_by_state"].items()]
    lines += ["# HELP matfarm_workers Render workers.", "# TYPE matfarm_workers gauge",
              f"matfarm_workers {state['workers']}",
              "# HELP matfarm_worker_utilisation Busy share of the render workers.",
              "# TYPE matfarm_worker_utilisation gauge",
              f"matfarm_worker_utilisation {state['utilisation']:.4f}",
              "# HELP matfarm_render_seconds Render latency.",
              "# TYPE matfarm_render_seconds histogram"]
    for bound in (*RENDER_BUCKETS, "+Inf"):
        lines.append(f'matfarm_render_seconds_bucket{{le="{bound}"}} '
                     f'{int(counters.get(f"render_bucket:{bound}", 0))}')
    lines += [f"matfarm_render_seconds_sum {counters.get('render_seconds_sum', 0.0)}",
              f"matfarm_render_seconds_count {int(counters.get('render_bucket:+Inf', 0))}",
              "# HELP matfarm_candidates_total Candidates the samplers produced.",
              "# TYPE matfarm_candidates_total counter",
              f"matfarm_candidates_total {counters.get('candidates', 0.0)}",
              "# HELP matfarm_sampler_seconds_total Time jobs waited for their samplers"
              " (candidates_total / this: sampler throughput).",
              "# TYPE matfarm_sampler_seconds_total counter",
              f"matfarm_sampler_seconds_total {counters.get('sampler_seconds', 0.0)}",
              "# HELP matfarm_renders_total Renders finished.",
              "# TYPE matfarm_renders_total counter",
              f"matfarm_renders_total {counters.get('renders', 0.0)}",
              "# HELP matfarm_renders_reused_total Renders a resumed job took from disk.",
              "# TYPE matfarm_renders_reused_total counter",
              f"matfarm_renders_reused_total {counters.get('renders_reused', 0.0)}"]
    return "\n".join(lines) + "\n"

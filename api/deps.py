# SPDX-License-Identifier: GPL-3.0-or-later
"""What the routes depend on: :class:`ApiSettings`, the :class:`Context` (the store, the
settings and the checks routes share) and the FastAPI dependencies ``ctx``, ``caller`` (a
bearer token's owner and role) and ``operator``."""

from __future__ import annotations

import asyncio
import errno
import json
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import msgspec
from fastapi import Depends, Request
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from matfarm.api.batches import BatchLimits
from matfarm.api.errors import ApiError
from matfarm.api.schemas import MAX_SPEC_BYTES, SpecIn, check_seed, decode, unknown_field
from matfarm.api.uploads import UploadLimits
from matfarm.errors import InputError
from matfarm.jobs.batches import KINDS, batch_spec, job_specs, with_job_specs
from matfarm.jobs.keys import PRIORITIES
from matfarm.jobs.models import JobSpec
from matfarm.jobs.store import TERMINAL, JobLimitError, JobRecord, JobStore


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
            given = decode(raw, SpecIn)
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
        check_seed(spec)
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
            given = decode(raw, Any)
        except msgspec.DecodeError as err:
            raise ApiError(400, "invalid_spec", f"spec is not JSON: {err}") from err
        if not isinstance(given, dict):
            raise ApiError(422, "invalid_spec", "spec must be a JSON object")
        try:
            spec = batch_spec(kind, given)
        except InputError as err:
            raise ApiError(422, "invalid_spec", str(err)) from err
        unknown = unknown_field(given, spec)
        if unknown is not None:
            raise ApiError(422, "invalid_spec", f"{kind} spec: unknown field {unknown!r}")
        for s in (spec, *job_specs(kind, spec)):
            check_seed(s)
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

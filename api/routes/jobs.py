# SPDX-License-Identifier: GPL-3.0-or-later
"""``/v1/jobs``: submit an image, list, read and cancel jobs, follow their progress, download
their artifacts."""

from __future__ import annotations

import re
from typing import Any

from fastapi import APIRouter, Depends, File, Form, Header, UploadFile
from fastapi.responses import FileResponse, JSONResponse, StreamingResponse

from matfarm.api.deps import Context, caller, ctx
from matfarm.api.errors import ERROR_RESPONSES, ApiError
from matfarm.api.schemas import job_view, page_cursor
from matfarm.api.uploads import check_image
from matfarm.errors import InputError
from matfarm.jobs.outputs import downloadable
from matfarm.jobs.store import STATES, TERMINAL

router = APIRouter(responses=ERROR_RESPONSES)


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
    return JSONResponse(job_view(rec, c), status_code=201 if created else 200)


@router.get("/v1/jobs", summary="List your jobs")
def list_jobs(state: str | None = None, limit: int = 50, cursor: float | None = None,
              all: bool = False, c: Context = Depends(ctx),
              who: tuple[str, str] = Depends(caller)) -> Any:
    if not 1 <= limit <= 500:
        raise ApiError(422, "invalid", "limit must be 1..500")
    if state is not None and state not in STATES:
        raise ApiError(422, "invalid", f"state must be one of {', '.join(STATES)}")
    owner = None if (all and who[1] == "operator") else who[0]
    recs, nxt = c.store.list(owner, state, limit, page_cursor(cursor))
    return {"jobs": [job_view(r, c) for r in recs], "next_cursor": nxt}


@router.get("/v1/jobs/{job_id}", summary="One job")
def get_job(job_id: str, c: Context = Depends(ctx),
            who: tuple[str, str] = Depends(caller)) -> Any:
    return job_view(c.own(job_id, who), c)


@router.post("/v1/jobs/{job_id}/cancel", summary="Cancel a job")
def cancel_job(job_id: str, c: Context = Depends(ctx),
               who: tuple[str, str] = Depends(caller)) -> Any:
    rec = c.own(job_id, who)
    if rec.state not in TERMINAL:
        rec = c.store.request_cancel(job_id)
    return job_view(rec, c)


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

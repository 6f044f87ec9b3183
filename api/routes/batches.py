# SPDX-License-Identifier: GPL-3.0-or-later
"""``/v1/batches``: submit a batch (eval, library, augment), list, read and cancel batches,
download their outputs one by one or as a zip."""

from __future__ import annotations

import asyncio
import time
from typing import Any

import msgspec
from fastapi import APIRouter, Depends, File, Form, Header, UploadFile
from fastapi.responses import FileResponse, JSONResponse

from matfarm.api.batches import check_files, output_file, write_archive
from matfarm.api.deps import Context, caller, ctx
from matfarm.api.errors import ERROR_RESPONSES, ApiError
from matfarm.api.schemas import job_view, page_cursor
from matfarm.errors import InputError
from matfarm.jobs.keys import PRIORITIES
from matfarm.jobs.store import TERMINAL, JobRecord

router = APIRouter(responses=ERROR_RESPONSES)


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
    return JSONResponse(job_view(rec, c), status_code=201 if created else 200)


@router.get("/v1/batches", summary="List your batches")
def list_batches(limit: int = 50, cursor: float | None = None, c: Context = Depends(ctx),
                 who: tuple[str, str] = Depends(caller)) -> Any:
    if not 1 <= limit <= 500:
        raise ApiError(422, "invalid", "limit must be 1..500")
    recs, nxt = c.store.list(who[0], None, limit, page_cursor(cursor))
    return {"batches": [job_view(r, c) for r in recs if r.kind != "run"],
            "next_cursor": nxt}


def _own_batch(c: Context, batch_id: str, who: tuple[str, str]) -> JobRecord:
    rec = c.own(batch_id, who)
    if rec.kind == "run":
        raise ApiError(404, "not_found", f"no batch {batch_id}")
    return rec


@router.get("/v1/batches/{batch_id}", summary="One batch")
def get_batch(batch_id: str, c: Context = Depends(ctx),
              who: tuple[str, str] = Depends(caller)) -> Any:
    return job_view(_own_batch(c, batch_id, who), c)


@router.post("/v1/batches/{batch_id}/cancel", summary="Cancel a batch")
def cancel_batch(batch_id: str, c: Context = Depends(ctx),
                 who: tuple[str, str] = Depends(caller)) -> Any:
    rec = _own_batch(c, batch_id, who)
    if rec.state not in TERMINAL:
        rec = c.store.request_cancel(batch_id)
    return job_view(rec, c)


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

# SPDX-License-Identifier: GPL-3.0-or-later
"""``/healthz`` (the process answers) and ``/readyz`` (Redis answers and a runner is live);
neither needs a token, and neither is in OpenAPI."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter, Depends

from matfarm.api.deps import Context, ctx
from matfarm.api.errors import ERROR_RESPONSES, ApiError

router = APIRouter(responses=ERROR_RESPONSES)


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

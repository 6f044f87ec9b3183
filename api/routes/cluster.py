# SPDX-License-Identifier: GPL-3.0-or-later
"""``/v1/me`` (who a token belongs to) and ``/v1/cluster*`` (operators): the workers, load
and queue, the render pool's size, a pool's autoscaling bounds."""

from __future__ import annotations

from typing import Any

import msgspec
from fastapi import APIRouter, Depends, Request

from matfarm.api.deps import Context, caller, ctx, operator
from matfarm.api.errors import ERROR_RESPONSES, ApiError
from matfarm.api.schemas import AutoscaleIn
from matfarm.errors import InputError
from matfarm.jobs.fleet import POOLS, AutoscaleConfig

router = APIRouter(responses=ERROR_RESPONSES)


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


def _autoscale_view(pool: str, cfg: Any) -> dict[str, Any]:
    from dataclasses import asdict

    out = asdict(cfg)
    return {"pool": pool, "min": out.pop("min_workers"), "max": out.pop("max_workers"), **out}


@router.get("/v1/cluster/autoscale", summary="A pool's autoscaling bounds (operators)")
def get_autoscale(pool: str = "render", c: Context = Depends(ctx),
                  who: tuple[str, str] = Depends(operator)) -> Any:
    if pool not in POOLS:
        raise ApiError(404, "not_found", f"no pool {pool!r} (pools: {', '.join(POOLS)})")
    return _autoscale_view(pool, c.store.autoscale(pool) or AutoscaleConfig())


@router.put("/v1/cluster/autoscale", summary="Set a pool's autoscaling bounds (operators)")
async def put_autoscale(request: Request, c: Context = Depends(ctx),
                        who: tuple[str, str] = Depends(operator)) -> Any:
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

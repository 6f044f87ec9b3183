# SPDX-License-Identifier: GPL-3.0-or-later
"""The web UI: ``/`` serves its page (``create_app`` mounts the rest of ``STATIC`` at
``/ui``); no token needed, not in OpenAPI."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fastapi import APIRouter
from fastapi.responses import FileResponse

from matfarm.api.errors import ERROR_RESPONSES

STATIC = Path(__file__).parents[1] / "static"
router = APIRouter(responses=ERROR_RESPONSES)


@router.get("/", include_in_schema=False)
def index() -> Any:
    return FileResponse(STATIC / "index.html")

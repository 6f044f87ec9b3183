# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared fixtures: real supervised Blender workers, corpus paths."""

from __future__ import annotations

import asyncio
import os
import re
import uuid
from pathlib import Path

import pytest

from matfarm.workers.protocol import RenderRequest
from matfarm.workers.settings import PRESETS, RenderSettings
from matfarm.workers.supervisor import Supervisor, WorkerSettings
from tests.service import service  # noqa: F401 - the job-service fixture

TESTS = Path(__file__).parent
CI = os.environ.get("CI", "").strip().lower() in ("1", "true", "yes")
"""``CI=true``: a test that would skip fails instead, naming what is missing (``gpu`` tests
excepted: no CI machine here has a GPU)."""
CORPUS_33 = TESTS / "corpus" / "compat33"
HOSTILE = TESTS / "corpus" / "hostile"


def hostile_expectation(text: str) -> tuple[str, tuple[str, ...]]:
    """What a hostile program's header promises: ``("rejected", ("policy", "syntax"))`` or
    ``("contained", kinds)`` with the error kinds it may end with (``# expect: contained
    (timeout|crash)``: whichever limit the load lets it reach first)."""
    m = re.search(r"^# expect: (rejected|contained)(?: \(([a-z|]+)\))?$", text, re.MULTILINE)
    assert m, "hostile programs declare '# expect: rejected' or '# expect: contained (kinds)'"
    if m.group(1) == "rejected":
        return "rejected", ("policy", "syntax")
    assert m.group(2), "a contained attack names the error kinds it ends with"
    return "contained", tuple(m.group(2).split("|"))

# Small and fast: for behaviour tests that do not judge validity.
FAST = RenderSettings(samples=1, resolution=64, timeout_s=60.0)
# The default preset at full size: for validity (the 12 KB rule is defined at 512x512).
FULL = RenderSettings()
# The test preset on one thread: for job-level tests that need the default's validity verdicts
# but do not judge image quality (128x128, 2 samples, its own measured threshold).
TEST = PRESETS["test"].replace(threads=1)


def request(source: str, settings: RenderSettings = FAST, **kw) -> RenderRequest:
    """A render request for ``source``."""
    return RenderRequest(request_id=uuid.uuid4().hex, source=source, settings=settings, **kw)


def render_all(pool, requests: dict) -> dict:
    """Submit every ``tag: request`` to a render pool at once; ``tag: result``."""
    async def go() -> dict:
        for tag, req in requests.items():
            pool.submit(tag, req)
        out = {}
        for _ in requests:
            tag, res = await pool.next()
            out[tag] = res
        return out
    return asyncio.run(go())


@pytest.fixture(scope="session")
def supervisor():
    """One persistent, supervised Blender worker for the whole session."""
    sup = Supervisor(WorkerSettings(render=FAST))
    yield sup
    sup.close()



@pytest.fixture(scope="session")
def library_cache(tmp_path_factory):
    """One library cache for the session (entries keyed by content hash): the ranking
    preset's renders come from the shipped set, anything else the library needs (another
    preset, the metrics' stored descriptors) is made once, not once per module."""
    return tmp_path_factory.mktemp("library-cache")


def _skip_reason(report: pytest.TestReport | pytest.CollectReport) -> str:
    longrepr = report.longrepr
    if isinstance(longrepr, tuple) and len(longrepr) == 3:
        return str(longrepr[2])
    return str(longrepr)


def _refuse_skip(report, where: str) -> None:
    report.outcome = "failed"
    report.longrepr = (f"CI=true: {where} would be skipped ({_skip_reason(report)}); in CI only "
                       "gpu tests may skip: install what it names (scripts/setup.sh --test)")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """Under ``CI=true`` a skipped test (not marked ``gpu``) is a failure."""
    outcome = yield
    report = outcome.get_result()
    if CI and report.skipped and not hasattr(report, "wasxfail") \
            and item.get_closest_marker("gpu") is None:
        _refuse_skip(report, "this test")


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    """Under ``CI=true`` a module skipped at import (``importorskip``) is a failure."""
    outcome = yield
    report = outcome.get_result()
    if CI and report.skipped:
        _refuse_skip(report, f"{collector.nodeid} (the whole module)")

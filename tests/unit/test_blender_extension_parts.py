# SPDX-License-Identifier: GPL-3.0-or-later
"""The Blender extension's parts that need no bpy (the client and the job session), and the
job-spec field it uses."""

from __future__ import annotations

import pytest

from blender_extension.client import Client, ServerError, check_url
from blender_extension.session import JobSession, Status
from matfarm.errors import InputError
from matfarm.jobs.models import JobSpec


def test_server_urls_are_checked_and_the_token_is_never_shown():
    assert check_url(" http://farm:8000/ ") == "http://farm:8000"
    for bad in ("farm:8000", "ftp://farm", "http://", ""):
        with pytest.raises(ServerError, match="must look like"):
            check_url(bad)
    client = Client("https://farm.example", "mf_secret")
    assert "mf_secret" not in repr(client) and "mf_secret" not in str(vars(client).keys())


def test_an_unreachable_server_is_a_clear_error():
    with pytest.raises(ServerError, match="cannot reach the matfarm server at http://127.0.0.1:9"):
        Client("http://127.0.0.1:9", "mf_x", timeout=5).me()


def test_the_session_downloads_the_best_and_the_asked_alternatives():
    session = JobSession(Client("http://x", ""), b"", "p.jpg", {}, top=1)
    try:
        names = ["best.py", "best.jpg", "best.blend", "result.json", "candidates/cand_000.jpg",
                 "candidates/cand_002.blend", "candidates/cand_002.jpg",
                 "candidates/cand_004.blend", "candidates/cand_004.jpg"]
        assert session.wanted(names) == ["best.blend", "best.jpg", "result.json",
                                         "candidates/cand_002.blend",
                                         "candidates/cand_002.jpg"]
    finally:
        session.cleanup()
    status = Status(phase="running", stage="mcmc", tried=5, valid=2, mcmc_done=3,
                    mcmc_total=10, best_loss=0.51234)
    assert status.line() == "refining (MCMC): 2 valid of 5 tried, MCMC 3/10, best loss 0.5123"
    assert Status(phase="running", state="queued").line() == "queued on the server"
    assert Status(phase="running", state="running", stage="colour_fit").line() == \
        "fitting colours"
    assert not status.finished and Status(phase="ready").finished


def test_export_top_is_bounded():
    assert JobSpec(export_top=10).check().export_top == 10
    with pytest.raises(InputError, match="export_top must be 0..10"):
        JobSpec(export_top=11).check()

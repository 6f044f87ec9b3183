# SPDX-License-Identifier: GPL-3.0-or-later
"""Every attack in the hostile corpus is rejected or contained, and leaves no trace."""

from __future__ import annotations

import glob
import os

import pytest

from matfarm.workers.supervisor import Supervisor, WorkerSettings
from tests.builders import noise_program
from tests.conftest import FAST, HOSTILE, hostile_expectation, request

pytestmark = pytest.mark.blender

ATTACK_LIMITS = FAST.replace(timeout_s=6.0, memory_mb=1536)
FILES = sorted(HOSTILE.glob("*.py"))
PASSWD_MARKER = "root:x:0:0"


@pytest.fixture(scope="module")
def guarded():
    sup = Supervisor(WorkerSettings(render=FAST))
    canary = sup.render(request(noise_program()))
    assert canary.jpeg_bytes > 0
    yield sup, canary.jpeg
    sup.close()


def test_corpus_is_large_enough():
    assert len(FILES) >= 25


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_attack_is_contained(guarded, path):
    sup, reference = guarded
    for stale in glob.glob("/tmp/matfarm_pwned_*"):
        os.remove(stale)
    text = path.read_bytes().decode("utf-8", "replace")
    res = sup.render(request(text, ATTACK_LIMITS))
    _, kinds = hostile_expectation(text)
    assert not res.valid and res.error_kind in kinds, (res.error_kind, res.reason)
    assert not glob.glob("/tmp/matfarm_pwned_*"), "the attack wrote a file"
    assert PASSWD_MARKER not in res.reason + res.stdout
    after = sup.render(request(noise_program()))
    assert after.jpeg == reference, "the worker no longer renders the studio unchanged"

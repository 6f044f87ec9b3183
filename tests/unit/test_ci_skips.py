# SPDX-License-Identifier: GPL-3.0-or-later
"""Under ``CI=true`` a test that would skip fails, naming why (``gpu`` tests excepted)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CONFTEST = """
from tests.conftest import pytest_make_collect_report, pytest_runtest_makereport  # noqa: F401
"""
TESTS = """
import pytest

def test_needs_a_tool():
    pytest.skip("the frobnicator is not installed")

@pytest.mark.skipif(True, reason="no frobnicator binary")
def test_marked():
    pass

@pytest.mark.gpu
def test_on_a_gpu():
    pytest.skip("no CUDA device")

def test_runs():
    assert True
"""
MODULE_SKIP = """
import pytest
pytest.importorskip("a_module_that_is_not_installed_anywhere")

def test_never_collected():
    pass
"""


def _run(tmp_path: Path, ci: str | None, *paths: str) -> str:
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    if ci is not None:
        env["CI"] = ci
    env["PYTHONPATH"] = str(ROOT)
    proc = subprocess.run([sys.executable, "-m", "pytest", "-q", "-rA", "-p", "no:cacheprovider",
                           "-W", "ignore::pytest.PytestUnknownMarkWarning",
                           "--rootdir", str(tmp_path), *(str(tmp_path / p) for p in paths)],
                          capture_output=True, text=True, env=env, cwd=tmp_path, timeout=300)
    return proc.stdout + proc.stderr


def test_skips_fail_under_ci_and_name_what_is_missing(tmp_path):
    (tmp_path / "conftest.py").write_text(CONFTEST)
    (tmp_path / "test_some.py").write_text(TESTS)
    (tmp_path / "test_module.py").write_text(MODULE_SKIP)
    out = _run(tmp_path, "true", "test_some.py")
    assert "1 failed, 1 passed, 1 skipped, 1 error" in out, out  # a skipif fails at setup
    assert "the frobnicator is not installed" in out and "no frobnicator binary" in out
    assert "SKIPPED" in out and "no CUDA device" in out  # only the gpu test skips
    module = _run(tmp_path, "true", "test_module.py")
    assert "1 error" in module and "a_module_that_is_not_installed_anywhere" in module, module
    local = _run(tmp_path, None, "test_some.py", "test_module.py")
    assert "1 passed, 4 skipped" in local, local

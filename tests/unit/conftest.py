# SPDX-License-Identifier: GPL-3.0-or-later
"""Unit tests run without Ray: starting it here is an error."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True)
def _no_ray(monkeypatch):
    try:
        import ray
    except ImportError:
        return
    def refuse(*args, **kwargs):
        raise RuntimeError("unit tests must not start Ray")
    monkeypatch.setattr(ray, "init", refuse)

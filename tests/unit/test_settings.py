# SPDX-License-Identifier: GPL-3.0-or-later
"""The environment reaches the parts it configures: worker recycling, render limits, scoring."""

from __future__ import annotations

from pathlib import Path

import pytest

from matfarm.errors import ConfigError
from matfarm.jobs.run import Farm
from matfarm.settings import load_settings
from matfarm.workers.studio import PRESETS, RenderSettings
from matfarm.workers.supervisor import WorkerSettings

ENV = {"MATFARM_MAX_RENDERS": "7", "MATFARM_RECYCLE_RSS_MB": "900",
       "MATFARM_RENDER_TIMEOUT_S": "9", "MATFARM_RENDER_MEMORY_MB": "2000",
       "MATFARM_VGG19_WEIGHTS": "/weights/vgg19.pth", "MATFARM_MAX_NODES": "64"}


def test_worker_settings_carry_recycling_and_limits_from_the_environment():
    env = load_settings(ENV)
    ws = WorkerSettings.from_settings(env, RenderSettings(threads=3))
    assert (ws.max_renders, ws.recycle_rss_mb, ws.max_nodes) == (7, 900.0, 64)
    assert ws.render.threads == 3 and ws.python == env.worker_python


def test_the_service_farm_applies_the_operator_render_limits_and_scoring():
    farm = Farm(pool=None, make_scorer=None, cache_dir=Path("/tmp"), settings=load_settings(ENV),
                threads=2)
    draft = farm.settings_for("draft")
    assert (draft.timeout_s, draft.memory_mb, draft.threads) == (9.0, 2000, 2)
    assert draft.samples == PRESETS["draft"].samples
    assert farm.scoring().vgg19_weights == "/weights/vgg19.pth"
    explicit = RenderSettings(timeout_s=50)
    pinned = Farm(pool=None, make_scorer=None, cache_dir=Path("/tmp"), settings=load_settings(ENV),
                  render_settings=explicit)
    assert pinned.settings_for("draft") is explicit  # a command's own settings win


def test_defaults_and_bad_values():
    farm = Farm(pool=None, make_scorer=None, cache_dir=Path("/tmp"), settings=load_settings({}))
    assert farm.settings_for("default") == PRESETS["default"]
    assert Farm(pool=None, make_scorer=None, cache_dir=Path("/tmp")).scoring() is None
    with pytest.raises(ConfigError, match="MATFARM_RENDER_TIMEOUT_S"):
        load_settings({"MATFARM_RENDER_TIMEOUT_S": "0"})
    with pytest.raises(ConfigError, match="MATFARM_RENDER_MEMORY_MB"):
        load_settings({"MATFARM_RENDER_MEMORY_MB": "12"})


def test_a_bad_setting_is_one_clear_line_and_exit_code_2(monkeypatch, capsys):
    from matfarm.cli import main

    monkeypatch.setenv("MATFARM_RENDER_TIMEOUT_S", "0")
    assert main(["runner"]) == 2
    assert capsys.readouterr().err == \
        "matfarm runner: MATFARM_RENDER_TIMEOUT_S must be at least 1, got 0\n"

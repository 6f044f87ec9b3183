# SPDX-License-Identifier: GPL-3.0-or-later
"""The environment reaches the parts it configures: worker recycling, render limits, scoring."""

from __future__ import annotations

from pathlib import Path

import pytest

from matfarm.errors import ConfigError
from matfarm.jobs.farm import Farm
from matfarm.settings import child_environment, load_settings
from matfarm.workers.settings import PRESETS, RenderSettings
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


def test_the_test_preset_is_small_with_its_own_validity_threshold():
    test, default = PRESETS["test"], PRESETS["default"]
    assert (test.resolution, test.samples) == (128, 2)
    assert default.min_jpeg_bytes == 12_000 and 0 < test.min_jpeg_bytes < 12_000
    assert test.to_dict()["min_jpeg_bytes"] == test.min_jpeg_bytes  # recorded with results
    with pytest.raises(ValueError, match="min_jpeg_bytes"):
        RenderSettings(min_jpeg_bytes=-1)


def test_a_bad_setting_is_one_clear_line_and_exit_code_2(monkeypatch, capsys):
    from matfarm.cli import main

    monkeypatch.setenv("MATFARM_RENDER_TIMEOUT_S", "0")
    assert main(["runner"]) == 2
    assert capsys.readouterr().err == \
        "matfarm runner: MATFARM_RENDER_TIMEOUT_S must be at least 1, got 0\n"


def test_the_openai_dialect_setting_reaches_the_sampler():
    from matfarm.samplers.registry import ModelChoice, model_factory

    assert load_settings({}).openai_dialect == "auto"
    env = load_settings({"MATFARM_OPENAI_DIALECT": "vllm",
                         "MATFARM_OPENAI_BASE_URL": "http://127.0.0.1:9/v1"})
    factory, _ = model_factory(ModelChoice(sampler="openai", model="m"), env, gpus=False)
    assert factory().settings.dialect == "vllm"
    with pytest.raises(ConfigError, match="MATFARM_OPENAI_DIALECT must be one of auto, openai,"
                                          " vllm"):
        load_settings({"MATFARM_OPENAI_DIALECT": "azure"})


def test_isolation_comes_from_the_environment():
    assert load_settings({}).isolation == "auto"
    ws = WorkerSettings.from_settings(load_settings({"MATFARM_ISOLATION": "basic"}))
    assert ws.isolation == "basic"
    with pytest.raises(ConfigError, match="MATFARM_ISOLATION must be one of"):
        load_settings({"MATFARM_ISOLATION": "paranoid"})


def test_the_child_environment_is_an_allow_list_without_secrets(tmp_path):
    env = {"PATH": "/usr/bin", "LANG": "C.UTF-8", "LC_ALL": "C", "OMP_NUM_THREADS": "2",
           "MATFARM_REDIS_URL": "redis://:pw@h/0", "MATFARM_OPENAI_API_KEY": "sk-1",
           "OPENAI_API_KEY": "sk-2", "MATFARM_TOKEN": "t", "RAY_AUTH_TOKEN": "r",
           "AWS_SECRET_ACCESS_KEY": "a", "LC_API_TOKEN": "sneaky", "HOME": "/root",
           "TMPDIR": "/var/tmp", "PYTHONPATH": "/opt/code"}
    out = child_environment(tmp_path, env)
    assert {k: out[k] for k in ("PATH", "LANG", "LC_ALL", "OMP_NUM_THREADS", "PYTHONPATH")} \
        == {"PATH": "/usr/bin", "LANG": "C.UTF-8", "LC_ALL": "C", "OMP_NUM_THREADS": "2",
            "PYTHONPATH": "/opt/code"}
    assert not {"MATFARM_REDIS_URL", "MATFARM_OPENAI_API_KEY", "OPENAI_API_KEY", "MATFARM_TOKEN",
                "RAY_AUTH_TOKEN", "AWS_SECRET_ACCESS_KEY", "LC_API_TOKEN"} & set(out)
    assert out["HOME"] == str(tmp_path / "home") and out["TMPDIR"] == str(tmp_path / "tmp")


def test_strict_isolation_that_cannot_run_refuses_to_start(monkeypatch, capsys, tmp_path):
    from matfarm.cli import main
    from matfarm.workers import isolation

    broken = tmp_path / "bwrap"
    broken.write_text("#!/bin/sh\necho 'bwrap: setting up uid map: Permission denied' >&2\n"
                      "exit 1\n")
    broken.chmod(0o755)
    monkeypatch.setattr(isolation, "bwrap", lambda: str(broken))
    problem = isolation.strict_problem.__wrapped__()  # the real probe, with that bwrap
    assert "uid map: Permission denied" in problem
    monkeypatch.setattr(isolation, "strict_problem", lambda: problem)
    assert isolation.resolve("auto") == "basic"
    monkeypatch.setenv("MATFARM_ISOLATION", "strict")
    assert main(["runner"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("matfarm runner: MATFARM_ISOLATION=strict is not available:"), err
    assert "apt-get install bubblewrap" in err and "MATFARM_ISOLATION=basic" in err

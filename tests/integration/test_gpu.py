# SPDX-License-Identifier: GPL-3.0-or-later
"""Cycles on an NVIDIA GPU and EEVEE: run where a GPU is present (bench/gpu_render_check.py
measures them); skipped elsewhere."""

from __future__ import annotations

import shutil

import pytest

from matfarm.workers.settings import RenderSettings
from matfarm.workers.supervisor import Supervisor, WorkerSettings
from tests.builders import noise_program
from tests.conftest import request

pytestmark = [pytest.mark.blender, pytest.mark.gpu,
              pytest.mark.skipif(shutil.which("nvidia-smi") is None,
                                 reason="no NVIDIA GPU on this machine (Cycles GPU and EEVEE"
                                        " are checked by bench/gpu_render_check.py on one)")]


@pytest.mark.parametrize("settings", [RenderSettings(device="optix"),
                                      RenderSettings(device="cuda"),
                                      RenderSettings(engine="eevee", samples=16)],
                         ids=["optix", "cuda", "eevee"])
def test_gpu_engines_render_valid(settings):
    with Supervisor(WorkerSettings(render=settings)) as sup:
        res = sup.render(request(noise_program(), settings))
    assert res.valid, res.reason


def test_a_strict_sandbox_renders_on_the_gpu():
    """The GPU's device nodes bound into the strict sandbox are enough for OptiX."""
    from matfarm.workers.isolation import strict_problem

    if strict_problem() is not None:
        pytest.fail(f"strict isolation unavailable on the GPU machine: {strict_problem()}")
    settings = RenderSettings(device="optix")
    with Supervisor(WorkerSettings(render=settings, isolation="strict")) as sup:
        assert sup.isolation == "strict"
        res = sup.render(request(noise_program(), settings))
    assert res.valid and res.isolation == "strict", res.reason

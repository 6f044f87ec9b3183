# SPDX-License-Identifier: GPL-3.0-or-later
"""The supervised Blender worker, with real bpy renders."""

from __future__ import annotations

import os
import signal
import threading
import time

import pytest

from matfarm.workers.protocol import AssetInfo
from matfarm.workers.settings import PRESETS, VALID_MIN_JPEG_BYTES, RenderSettings
from matfarm.workers.supervisor import Supervisor, WorkerSettings
from tests.builders import flat_principled_program, noise_program, program, uniform_program
from tests.conftest import FAST, FULL, request
from tests.native_crash import MARKER, launcher
from tests.procs import cpu_seconds

pytestmark = pytest.mark.blender


def test_textured_program_is_valid(supervisor):
    res = supervisor.render(request(noise_program(), FULL))
    assert res.valid, res.reason
    assert res.error_kind is None
    assert res.jpeg_bytes == len(res.jpeg) >= 12_000
    assert res.jpeg[:2] == b"\xff\xd8"
    assert res.exec_s > 0 and res.render_s > 0
    assert res.dialect == "3.3"


def test_uniform_colour_is_degenerate_under_default_preset(supervisor):
    flats = [uniform_program(c) for c in [(0.5, 0.3, 0.2, 1.0), (0.9, 0.9, 0.9, 1.0),
                                          (0.05, 0.2, 0.6, 1.0)]]
    flats += [flat_principled_program(), flat_principled_program((0.8, 0.8, 0.8, 1.0), 0.5)]
    for src in flats:
        res = supervisor.render(request(src, FULL))
        assert not res.valid
        assert res.error_kind == "degenerate"
        assert res.jpeg_bytes < 12_000
        assert "12000" in res.reason


def test_the_test_preset_judges_with_its_own_threshold(supervisor):
    """At 128x128 a textured program is ~a tenth of its 512 px size: the test preset's own
    threshold keeps the default's verdicts where the paper's 12,000 B would call it flat."""
    test = PRESETS["test"]
    textured = supervisor.render(request(noise_program(), test))
    assert textured.valid, textured.reason
    assert test.min_jpeg_bytes <= textured.jpeg_bytes < VALID_MIN_JPEG_BYTES
    flat = supervisor.render(request(uniform_program(), test))
    assert not flat.valid and flat.error_kind == "degenerate"
    assert f"under the {test.min_jpeg_bytes}-byte" in flat.reason
    paper = supervisor.render(request(noise_program(), test.replace(
        min_jpeg_bytes=VALID_MIN_JPEG_BYTES)))
    assert not paper.valid and paper.jpeg == textured.jpeg  # same pixels, another rule


def test_the_test_preset_gives_the_default_verdicts_near_the_rule(supervisor):
    """Flat colours stay invalid and the library's smallest valid materials (14.6-17.6 KB at
    the default preset, the nearest above the rule) stay valid at the test preset. (A flat
    blue Principled with roughness 0.2, 10.8 KB at the default, is one of the 8 of 678
    programs whose verdict the test preset gets wrong: BENCHMARKS.md, "Test suite".)"""
    from matfarm.materials.library import entries

    test = PRESETS["test"]
    flats = [uniform_program(c) for c in [(0.5, 0.3, 0.2, 1.0), (0.9, 0.9, 0.9, 1.0),
                                          (0.05, 0.2, 0.6, 1.0)]]
    flats.append(flat_principled_program((0.8, 0.8, 0.8, 1.0), 0.5))
    for src in flats:
        res = supervisor.render(request(src, test))
        assert not res.valid and res.error_kind == "degenerate", res.jpeg_bytes
    nearest = {"concrete/white_matte_wall_paint", "leather/forest_green_suede",
               "concrete/beige_eggshell_wall_paint"}
    sources = {e.key: e.source for e in entries() if e.key in nearest}
    assert set(sources) == nearest
    for key, src in sources.items():
        res = supervisor.render(request(src, test))
        assert res.valid, (key, res.reason)


def test_same_program_renders_same_pixels(supervisor):
    a = supervisor.render(request(noise_program()))
    b = supervisor.render(request(uniform_program()))
    c = supervisor.render(request(noise_program()))
    assert a.jpeg == c.jpeg != b.jpeg


def test_runtime_error_names_the_program_line(supervisor):
    src = program("out = nodes.new('ShaderNodeOutputMaterial')", "x = nodes.new('NoSuchNode')")
    res = supervisor.render(request(src))
    assert res.error_kind == "runtime"
    assert res.line == 8
    assert "NoSuchNode" in res.reason


def test_wrong_socket_value_is_runtime_error(supervisor):
    src = program("b = nodes.new('ShaderNodeBsdfPrincipled')",
                  "b.inputs[0].default_value = 0.5")
    res = supervisor.render(request(src))
    assert res.error_kind == "runtime" and res.line == 8


def test_syntax_and_policy_errors(supervisor):
    res = supervisor.render(request(program("x = (")))
    assert res.error_kind == "syntax"
    res = supervisor.render(request(program("import os")))
    assert res.error_kind == "policy" and res.line == 7


def test_missing_entry_point_and_bad_output(supervisor):
    res = supervisor.render(request("import bpy\n"))
    assert res.error_kind == "policy"
    res = supervisor.render(request(program("pass")))
    assert res.error_kind == "degenerate"  # ran, but an empty material shows nothing


def test_timeout_kills_and_replaces_the_worker():
    with Supervisor(WorkerSettings(render=FAST)) as sup:
        pid = sup.start().pid
        res = sup.render(request(program("while True:", "    pass"),
                                 FAST.replace(timeout_s=3.0)))
        assert res.error_kind == "timeout"
        assert not res.valid
        ok = sup.render(request(noise_program()))
        assert ok.jpeg_bytes > 0 and ok.worker_pid != pid


def test_memory_limit_is_enforced_from_outside():
    with Supervisor(WorkerSettings(render=FAST)) as sup:
        src = program("x = [0.5]", "for i in range(40):", "    x = x + x")
        t0 = time.monotonic()
        res = sup.render(request(src, FAST.replace(memory_mb=1024)))
        assert res.error_kind == "crash"
        assert "memory limit" in res.reason
        assert time.monotonic() - t0 < 60
        assert sup.render(request(noise_program())).jpeg_bytes > 0


def test_killed_worker_is_a_crash_and_recovers():
    with Supervisor(WorkerSettings(render=FAST)) as sup:
        pid = sup.start().pid
        slow = FAST.replace(resolution=512, samples=256, timeout_s=120)
        threading.Timer(1.0, os.kill, (pid, signal.SIGKILL)).start()
        res = sup.render(request(noise_program(), slow))
        assert res.error_kind == "crash"
        assert "SIGKILL" in res.reason
        again = sup.render(request(noise_program()))
        assert again.jpeg_bytes > 0 and again.worker_pid != pid


def test_blender_crashing_in_native_code_mid_render_is_a_crash_and_recovers(tmp_path):
    # The child runs through tests/native_crash.py: a SIGSEGV inside bpy.ops.render.render.
    settings = WorkerSettings(render=FAST, python=str(launcher(tmp_path)))
    with Supervisor(settings) as sup:
        before = sup.render(request(noise_program()))
        crashed = sup.render(request(noise_program() + f"\n# {MARKER}\n"))
        assert crashed.error_kind == "crash" and "SIGSEGV" in crashed.reason, crashed.reason
        again = sup.render(request(noise_program()))
        assert again.jpeg == before.jpeg and again.worker_pid != before.worker_pid
        assert sup.starts == 2


def test_worker_is_recycled_after_max_renders():
    with Supervisor(WorkerSettings(render=FAST, max_renders=2)) as sup:
        pids = [sup.render(request(noise_program())).worker_pid for _ in range(5)]
        assert pids[0] == pids[1] != pids[2] == pids[3] != pids[4]
        assert sup.starts == 3


@pytest.mark.skipif(len(os.sched_getaffinity(0)) < 2, reason="needs two CPUs")
def test_one_thread_worker_renders_on_one_core_and_a_new_thread_count_restarts_it():
    # Blender's task pool used to be sized for every core: a 1-thread render then kept an idle
    # pool thread spinning on a second core (two cores of CPU time per render second).
    one = FAST.replace(resolution=256, samples=16, threads=1)
    with Supervisor(WorkerSettings(render=one)) as sup:
        sup.render(request(noise_program(), one))
        pid = sup.pid
        cpu, start = cpu_seconds(pid), time.perf_counter()
        res = sup.render(request(noise_program(), one))
        wall, cpu = time.perf_counter() - start, cpu_seconds(pid) - cpu
        assert res.worker_pid == pid and res.render_s > 0.5, res.render_s
        assert cpu < 1.3 * wall, f"{cpu:.2f} CPU-s in {wall:.2f} s"
        # started on one CPU, then every thread may run anywhere again
        masks = {t: os.sched_getaffinity(int(t)) for t in os.listdir(f"/proc/{pid}/task")}
        assert all(m == os.sched_getaffinity(0) for m in masks.values()), masks
        every = sup.render(request(noise_program(), one.replace(threads=0)))
        assert every.jpeg == res.jpeg and every.worker_pid != pid and sup.starts == 2


def test_render_settings_apply_per_request(supervisor):
    small = supervisor.render(request(noise_program(), FAST.replace(resolution=32)))
    big = supervisor.render(request(noise_program(), FAST.replace(resolution=128)))
    assert small.jpeg_bytes < big.jpeg_bytes


def test_export_blend_as_asset_with_preview(supervisor, tmp_path):
    asset = AssetInfo(name="Rusty", description="from a test", tags=("metal", "rust"))
    res = supervisor.render(request(noise_program(), FAST, export_blend=True, asset=asset))
    assert res.valid or res.error_kind == "degenerate"
    assert len(res.blend) > 1000
    path = tmp_path / "rusty.blend"
    path.write_bytes(res.blend)
    check = tmp_path / "check.py"
    check.write_text(
        "import bpy, sys\n"
        f"path = {str(path)!r}\n"
        "with bpy.data.libraries.load(path, assets_only=True) as (src, dst):\n"
        "    names = [str(n) for n in src.materials]\n"
        "    dst.materials = list(names)\n"
        "m = dst.materials[0]\n"
        "p = m.preview\n"
        "px = list(p.image_pixels_float)\n"
        "tags = sorted(t.name for t in m.asset_data.tags)\n"
        "print('RESULT', names, m.asset_data is not None, tags,"
        " m.asset_data.description, tuple(p.image_size), max(px) > 0.05)\n")
    import subprocess
    import sys
    out = subprocess.run([sys.executable, str(check)], capture_output=True, text=True,
                         timeout=120)
    line = next(x for x in out.stdout.splitlines() if x.startswith("RESULT"))
    assert "['Rusty'] True ['metal', 'rust'] from a test (256, 256) True" in line


def test_render_settings_validation():
    with pytest.raises(ValueError):
        RenderSettings(engine="povray")
    with pytest.raises(ValueError):
        RenderSettings(samples=0)


@pytest.mark.slow
def test_eevee_renders_headless():
    """EEVEE works without a GPU through software EGL (slowly: ~30 s even at 64 px)."""
    eevee = FAST.replace(engine="eevee", resolution=64, samples=1, timeout_s=600)
    with Supervisor(WorkerSettings(render=eevee)) as sup:
        a = sup.render(request(noise_program(), eevee))
        b = sup.render(request(uniform_program(), eevee))
    assert a.error_kind in (None, "degenerate") and a.jpeg_bytes > 0, a.reason
    assert a.jpeg != b.jpeg

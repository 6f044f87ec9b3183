# SPDX-License-Identifier: GPL-3.0-or-later
"""Node groups from a library, nothing leaking between programs, flat memory over many renders."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest

from matfarm.workers.supervisor import Supervisor, WorkerSettings
from tests.builders import noise_program, program
from tests.conftest import FAST, request

pytestmark = pytest.mark.blender

MAKE_LIBRARY = textwrap.dedent("""
    import bpy, sys
    g = bpy.data.node_groups.new("StoneMix", "ShaderNodeTree")
    g.interface.new_socket("Scale", in_out="INPUT", socket_type="NodeSocketFloat")
    g.interface.new_socket("Color", in_out="OUTPUT", socket_type="NodeSocketColor")
    gi, go = g.nodes.new("NodeGroupInput"), g.nodes.new("NodeGroupOutput")
    noise = g.nodes.new("ShaderNodeTexNoise")
    g.links.new(gi.outputs[0], noise.inputs["Scale"])
    g.links.new(noise.outputs["Color"], go.inputs[0])
    bpy.data.libraries.write(sys.argv[-1], {g}, fake_user=True)
""")

GROUP_PROGRAM = program(
    "out = nodes.new('ShaderNodeOutputMaterial')",
    "bsdf = nodes.new('ShaderNodeBsdfDiffuse')",
    "grp = nodes.new('ShaderNodeGroup')",
    "grp.node_tree = bpy.data.node_groups['StoneMix']",
    "links.new(bsdf.outputs[0], out.inputs[0])",
    "links.new(grp.outputs[0], bsdf.inputs[0])",
    "grp.inputs[0].default_value = 12.0",
)


@pytest.fixture(scope="module")
def library(tmp_path_factory):
    root = tmp_path_factory.mktemp("groups")
    script = root / "make.py"
    script.write_text(MAKE_LIBRARY)
    subprocess.run([sys.executable, str(script), str(root / "stone.blend")], check=True,
                   capture_output=True, timeout=120)
    (root / "index.json").write_text(json.dumps(
        {"groups": {"StoneMix": {"file": "stone.blend"}}}))
    return root


def test_program_uses_a_library_group(library):
    with Supervisor(WorkerSettings(render=FAST, group_library=str(library))) as sup:
        res = sup.render(request(GROUP_PROGRAM, FAST.replace(resolution=128, samples=2)))
        assert res.error_kind in (None, "degenerate"), res.reason
        assert res.node_count == 3
        # the group is removed after the request and loaded again for the next one
        again = sup.render(request(GROUP_PROGRAM, FAST.replace(resolution=128, samples=2)))
        assert again.jpeg == res.jpeg


def test_missing_group_is_a_runtime_error_naming_it(library):
    src = GROUP_PROGRAM.replace("StoneMix", "NoSuchGroup")
    with Supervisor(WorkerSettings(render=FAST, group_library=str(library))) as sup:
        res = sup.render(request(src))
    assert res.error_kind == "runtime"
    assert "NoSuchGroup" in res.reason and res.line == 10


def test_nothing_leaks_from_one_program_into_the_next(supervisor):
    leaky = program(
        "out = nodes.new('ShaderNodeOutputMaterial')",
        "e = nodes.new('ShaderNodeEmission')",
        "links.new(e.outputs[0], out.inputs[0])",
        "e.inputs[0].default_value = [1.0, 0.0, 0.0, 1.0]",
        "e.name = 'Leak'",
    )
    reference = supervisor.render(request(noise_program()))
    supervisor.render(request(leaky))
    after = supervisor.render(request(noise_program()))
    assert after.jpeg == reference.jpeg
    assert after.node_count == reference.node_count


@pytest.mark.slow
def test_memory_stays_flat_over_500_renders():
    """500 consecutive programs in one child: resident memory must not creep up."""
    settings = FAST.replace(resolution=64, samples=1)
    with Supervisor(WorkerSettings(render=settings, max_renders=10_000)) as sup:
        rss = []
        for i in range(500):
            res = sup.render(request(noise_program(scale=2.0 + i % 17), settings))
            assert res.jpeg_bytes > 0, res.reason
            rss.append(res.rss_mb)
        assert sup.starts == 1
    early = sum(rss[50:100]) / 50
    late = sum(rss[450:500]) / 50
    assert late - early < 25.0, f"memory grew from {early:.1f} to {late:.1f} MiB"

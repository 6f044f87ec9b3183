# SPDX-License-Identifier: GPL-3.0-or-later
"""The socket-availability table is Blender's answer: rebuilt with bpy, it is the file shipped,
and a live node agrees with what ``materials.relevance`` reads from it."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from matfarm.materials import relevance
from matfarm.materials.graph import GraphNode, MaterialGraph

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "materials" / "data"


def test_the_shipped_table_is_what_blender_says(tmp_path):
    out = tmp_path / "availability.json"
    run = subprocess.run([sys.executable, str(DATA / "build_availability.py"),
                          str(DATA / "ranges-5.0.1.json"), str(out)],
                         capture_output=True, text=True, timeout=300, check=False)
    assert run.returncode == 0, run.stderr[-2000:]
    rebuilt = json.loads(out.read_text(encoding="utf-8"))
    shipped = json.loads(relevance.AVAILABILITY_FILE.read_text(encoding="utf-8"))
    assert rebuilt == shipped
    assert {"ShaderNodeMix", "ShaderNodeMath", "ShaderNodeTexVoronoi",
            "ShaderNodeBsdfPrincipled"} <= set(shipped["nodes"])


PROBE = """
import json, sys
import bpy
mat = bpy.data.materials.new("probe")
mat.use_nodes = True
node = mat.node_tree.nodes.new(sys.argv[1])
for pair in sys.argv[2:]:
    key, value = pair.split("=")
    setattr(node, key, value)
print(json.dumps(sorted(s.identifier for s in node.inputs if not s.enabled)))
"""


@pytest.mark.parametrize(("node_type", "attrs"), [
    ("ShaderNodeMix", {"data_type": "VECTOR", "factor_mode": "NON_UNIFORM", "blend_type": "MIX"}),
    ("ShaderNodeMapRange", {"data_type": "FLOAT", "interpolation_type": "STEPPED"}),
    ("ShaderNodeVectorMath", {"operation": "SCALE"}),
    ("ShaderNodeTexNoise", {"noise_dimensions": "4D", "noise_type": "HETERO_TERRAIN"}),
])
def test_a_live_node_agrees_with_the_table(tmp_path, node_type, attrs):
    script = tmp_path / "probe.py"
    script.write_text(PROBE, encoding="utf-8")
    run = subprocess.run([sys.executable, str(script), node_type,
                          *[f"{k}={v}" for k, v in attrs.items()]],
                         capture_output=True, text=True, timeout=120, check=False)
    assert run.returncode == 0, run.stderr[-2000:]
    live = json.loads(run.stdout.strip().splitlines()[-1])
    graph = MaterialGraph(nodes=[GraphNode(name="N", type=node_type, attrs=attrs)], links=[],
                          blender="5.0.1")
    assert sorted(relevance.disabled_inputs(graph, "N")) == live
    assert live, "each of these modes switches some input off"

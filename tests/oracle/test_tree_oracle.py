# SPDX-License-Identifier: GPL-3.0-or-later
"""The tree oracle: matfarm's 3.3 conversion builds the tree Blender's own versioning builds.

Every program of ``tests/corpus/compat33`` and ``tests/corpus/compat33_oracle`` (hidden-style
cases aimed at the conversions' branches) is built in Debian's Blender 3.4.1 and saved; bpy
5.0.1 opens each file (versioning it) and compares it node by node with what matfarm builds
(``tests/oracle/tree_oracle.py``). The differences of each program must be exactly those listed
in ``known_tree_differences.json``: a new one fails, and so does a listed one that is gone.

One Blender 3.4.1 process builds every file and one bpy process reads every tree (a
session-scoped fixture). The comparator's own tests at the end need neither.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from matfarm.materials.graph import GraphLink, GraphNode, MaterialGraph, Ramp, RampStop
from tests.conftest import CORPUS_33
from tests.oracle.fidelity import oracle_binary
from tests.oracle.tree_oracle import (
    NodeExtra,
    TreePair,
    TreeSide,
    build_blends,
    collect_in_child,
    compare,
    counts,
    match_nodes,
)

ORACLE_CASES = CORPUS_33.parent / "compat33_oracle"
PROGRAMS = sorted(CORPUS_33.glob("*.py")) + sorted(ORACLE_CASES.glob("*.py"))
KNOWN_FILE = Path(__file__).with_name("known_tree_differences.json")
NO_ORACLE = "Debian's Blender 3.4.1 (apt package 'blender') is absent"


def known() -> dict[str, dict[str, str]]:
    """Program stem -> accepted difference -> its reason."""
    return json.loads(KNOWN_FILE.read_text(encoding="utf-8"))["programs"]


@pytest.fixture(scope="session")
def tree_pairs(tmp_path_factory):
    """(Blender 3.4.1 build status, both trees) of every program."""
    root = tmp_path_factory.mktemp("tree-oracle")
    status = build_blends(oracle_binary(), PROGRAMS, root)
    return status, collect_in_child(PROGRAMS, root, root)


@pytest.mark.parametrize("path", PROGRAMS, ids=[p.stem for p in PROGRAMS])
@pytest.mark.blender
@pytest.mark.oracle
@pytest.mark.skipif(oracle_binary() is None, reason=NO_ORACLE)
def test_tree_matches_blender_versioning(tree_pairs, path):
    status, pairs = tree_pairs
    assert status.get(path.stem) == "ok", f"Blender 3.4.1: {status.get(path.stem)}"
    pair = pairs[path.stem]
    diffs = compare(pair)
    expected = known().get(path.stem, {})
    new = [d for d in diffs if d not in expected]
    gone = [d for d in expected if d not in diffs]
    assert counts(pair)["nodes"] > 0 or expected, diffs
    assert not new and not gone, "\n".join(
        [f"{path.stem}: {len(new)} new, {len(gone)} listed but gone"]
        + [f"  new: {d}" for d in new] + [f"  gone: {d}" for d in gone])


def test_known_table_names_real_programs_with_reasons():
    stems = {p.stem for p in PROGRAMS}
    table = known()
    assert set(table) <= stems, sorted(set(table) - stems)
    for stem, entries in table.items():
        for diff, reason in entries.items():
            assert diff and reason.strip() and "\n" not in reason, (stem, diff)


def test_programs_are_found():
    assert len(sorted(CORPUS_33.glob("*.py"))) >= 37 and len(sorted(ORACLE_CASES.glob("*.py"))) >= 9


# -- the comparator on hand-made graphs (no Blender) ----------------------------------------

def _graph(nodes, links):
    return MaterialGraph(nodes=nodes, links=[GraphLink(*lk) for lk in links])


def _side(graph, **extra):
    return TreeSide(graph=graph,
                    nodes={n.name: extra.get(n.name, NodeExtra()) for n in graph.nodes})


OUT = GraphNode(name="Material Output", type="ShaderNodeOutputMaterial")


def test_compare_of_equal_trees_is_empty():
    g = _graph([OUT, GraphNode(name="Emission", type="ShaderNodeEmission",
                               inputs={"Strength": 1.0})],
               [("Emission", "Emission", "Material Output", "Surface")])
    pair = TreePair(blender=_side(g), matfarm=_side(g))
    assert compare(pair) == []
    assert counts(pair) == {"nodes": 2, "links": 1, "values": 3}


def test_compare_reports_inserted_nodes_links_values_and_properties():
    ramp = Ramp(color_mode="RGB", interpolation="LINEAR", hue_interpolation="NEAR",
                stops=[RampStop(position=0.0, color=[0, 0, 0, 1]),
                       RampStop(position=1.0, color=[1, 1, 1, 1])])
    blender = _graph(
        [OUT, GraphNode(name="Emission", type="ShaderNodeEmission", inputs={"Color": [1, 0, 0, 1]}),
         GraphNode(name="Musgrave Texture", type="ShaderNodeTexNoise",
                   inputs={"Detail": 2.0, "Scale": 5.0}, attrs={"noise_type": "FBM"}),
         GraphNode(name="Math", type="ShaderNodeMath", inputs={"Value_001": 0.5},
                   attrs={"operation": "MULTIPLY"}),
         GraphNode(name="ColorRamp", type="ShaderNodeValToRGB", ramp=ramp)],
        [("Emission", "Emission", "Material Output", "Surface"),
         ("Math", "Value", "Emission", "Strength"),
         ("Musgrave Texture", "Fac", "Math", "Value"),
         ("Musgrave Texture", "Fac", "ColorRamp", "Fac")])
    moved = Ramp(color_mode="RGB", interpolation="LINEAR", hue_interpolation="NEAR",
                 stops=[RampStop(position=0.2, color=[0, 0, 0, 1]),
                        RampStop(position=1.0, color=[1, 1, 1, 1])])
    ours = _graph(
        [OUT, GraphNode(name="Emission", type="ShaderNodeEmission", inputs={"Color": [1, 0, 0, 1]}),
         GraphNode(name="Noise Texture", type="ShaderNodeTexNoise",
                   inputs={"Detail": 2.00001, "Scale": 4.0}, attrs={"noise_type": "RIDGED"}),
         GraphNode(name="Color Ramp", type="ShaderNodeValToRGB", ramp=moved)],
        [("Emission", "Emission", "Material Output", "Surface"),
         ("Noise Texture", "Fac", "Emission", "Strength"),
         ("Noise Texture", "Fac", "Color Ramp", "Fac")])
    diffs = compare(TreePair(blender=_side(blender), matfarm=_side(
        ours, **{"Color Ramp": NodeExtra(mute=True)})))
    assert diffs == sorted([
        "link only in Blender: 'Math'.Value -> 'Emission'.Strength",
        "link only in Blender: 'Musgrave Texture'.Fac -> 'Math'.Value",
        "link only in matfarm: 'Musgrave Texture'.Fac -> 'Emission'.Strength",
        "node 'ColorRamp' (matfarm 'Color Ramp'): muted: Blender False, matfarm True",
        "node 'ColorRamp' (matfarm 'Color Ramp'): ramp stop 0 position: Blender 0, matfarm 0.2",
        "node 'Math' ShaderNodeMath only in Blender",
        "node 'Musgrave Texture' (matfarm 'Noise Texture'): input Scale: Blender 5, matfarm 4",
        "node 'Musgrave Texture' (matfarm 'Noise Texture'): property noise_type:"
        " Blender 'FBM', matfarm 'RIDGED'",
    ])


def test_matching_follows_links_not_names():
    # Both trees have a "Noise Texture", but in matfarm it is the converted Musgrave.
    def tex(name, scale):
        return GraphNode(name=name, type="ShaderNodeTexNoise", inputs={"Scale": scale})

    mix = GraphNode(name="Mix", type="ShaderNodeMix")
    blender = _graph([OUT, mix, tex("Noise Texture", 2.0), tex("Musgrave Texture", 9.0)],
                     [("Mix", "Result_Color", "Material Output", "Surface"),
                      ("Noise Texture", "Color", "Mix", "A_Color"),
                      ("Musgrave Texture", "Fac", "Mix", "B_Color")])
    ours = _graph([OUT, mix, tex("Noise Texture", 9.0), tex("Noise Texture.001", 2.0)],
                  [("Mix", "Result_Color", "Material Output", "Surface"),
                   ("Noise Texture.001", "Color", "Mix", "A_Color"),
                   ("Noise Texture", "Fac", "Mix", "B_Color")])
    assert match_nodes(blender, ours) == {"Material Output": "Material Output", "Mix": "Mix",
                                          "Noise Texture": "Noise Texture.001",
                                          "Musgrave Texture": "Noise Texture"}
    assert compare(TreePair(blender=_side(blender), matfarm=_side(ours))) == []


def test_values_on_unavailable_sockets_are_marked_and_linked_inputs_skipped():
    a = _graph([OUT, GraphNode(name="Math", type="ShaderNodeMath",
                               inputs={"Value": 1.0, "Value_002": 0.5})],
               [("Math", "Value", "Material Output", "Displacement")])
    b = _graph([OUT, GraphNode(name="Math", type="ShaderNodeMath",
                               inputs={"Value_001": 3.0, "Value_002": 0.0}),
                GraphNode(name="Clamp", type="ShaderNodeClamp")],
               [("Math", "Value", "Material Output", "Displacement"),
                ("Clamp", "Result", "Math", "Value")])
    diffs = compare(TreePair(blender=_side(a, Math=NodeExtra(unavailable=["Value_002"])),
                             matfarm=_side(b)))
    assert diffs == [
        "link only in matfarm: matfarm 'Clamp'.Result -> 'Math'.Value",
        "node 'Clamp' ShaderNodeClamp only in matfarm",
        "node 'Math': input Value_001: matfarm 3, absent in Blender",
        "node 'Math': input Value_002 (unavailable socket): Blender 0.5, matfarm 0",
    ]


def test_a_missing_tree_is_one_difference():
    assert compare(TreePair(error="Blender 3.4.1 wrote no x.blend")) == [
        "no comparison: Blender 3.4.1 wrote no x.blend"]

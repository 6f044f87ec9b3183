# SPDX-License-Identifier: GPL-3.0-or-later
"""The program model against real Blender: vlmaterial round trips, stable parameter ids,
mutated programs that run and render, and materials read from .blend files."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from matfarm.materials.library import entries
from matfarm.materials.mutate import mutate
from matfarm.materials.params import parameter_space
from matfarm.materials.transpile import to_named, write_program
from matfarm.workers.settings import RenderSettings
from tests.conftest import CORPUS_33, TEST, request

pytestmark = pytest.mark.blender
CORPUS = sorted(CORPUS_33.glob("*.py"))
LIBRARY = [e.path for e in entries()]
PROGRAMS = CORPUS + LIBRARY
SMALL = RenderSettings(samples=2, resolution=96)


def _describe(supervisor, source, **kw):
    res = supervisor.render(request(source, render=False, describe=True, **kw))
    assert res.error_kind is None, res.reason
    return res


def _vl(res):
    return write_program(res.graph, "vlmaterial", res.program_graph)


@pytest.mark.parametrize("path", PROGRAMS, ids=[p.stem for p in PROGRAMS])
def test_vlmaterial_round_trip_is_a_fixed_point(supervisor, path):
    first, _ = _vl(_describe(supervisor, path.read_text()))
    again = _describe(supervisor, first)
    assert again.dialect == "3.3"  # no header: the paper's format
    second, notes = _vl(again)
    assert second == first
    assert notes == []  # a 3.3 program is written from its own graph, nothing lost
    assert "inputs['" not in first  # sockets by 3.3 index


@pytest.mark.parametrize("path", CORPUS, ids=[p.stem for p in CORPUS])
def test_vlmaterial_program_renders_like_the_original(supervisor, path):
    original = supervisor.render(request(path.read_text(), SMALL, describe=True))
    text, _ = write_program(original.graph, "vlmaterial", original.program_graph)
    again = supervisor.render(request(text, SMALL))
    assert again.jpeg == original.jpeg


def test_vlmaterial_of_current_programs_lists_what_33_cannot_say(supervisor):
    by_key = {e.key: e.path for e in entries()}
    res = _describe(supervisor, by_key["leather/black_nappa_leather"].read_text())
    text, notes = _vl(res)
    assert "ShaderNodeTexMusgrave" in text  # ridged multifractal noise maps back to Musgrave
    assert any("normalized multifractal" in n for n in notes)
    assert any("Filter Width" in n for n in notes)  # 5.0 default bump filter width
    res = _describe(supervisor, by_key["wood/oak_floor_planks"].read_text())
    text, notes = _vl(res)
    assert "ShaderNodeMixRGB" in text and "ShaderNodeMix'" not in text
    assert all("Filter Width" in n for n in notes)


@pytest.mark.parametrize("path", PROGRAMS[::4], ids=[p.stem for p in PROGRAMS[::4]])
def test_parameter_ids_survive_transpiling(supervisor, path):
    res = _describe(supervisor, path.read_text())
    ids = [p.id for p in parameter_space(res.graph)]
    again = _describe(supervisor, to_named(res.graph))
    assert [p.id for p in parameter_space(again.graph)] == ids
    if res.program_graph is not None:
        ids33 = [p.id for p in parameter_space(res.program_graph)]
        back = _describe(supervisor, _vl(res)[0])
        assert [p.id for p in parameter_space(back.program_graph)] == ids33


def test_mutated_programs_are_accepted_and_carry_their_values(supervisor):
    rng = np.random.default_rng(2024)
    ran = 0
    for path in PROGRAMS:
        res = _describe(supervisor, path.read_text())
        for mode in ("aug", "mcmc"):
            if res.program_graph is not None:
                m = mutate(res.program_graph, rng, mode)
                text, _ = write_program(m.graph, "vlmaterial", m.graph)
                back = _describe(supervisor, text).program_graph
                tol = 5e-3  # the paper's rounding
            else:
                m = mutate(res.graph, rng, mode)
                text = to_named(m.graph)
                back = _describe(supervisor, text).graph
                tol = 1e-6
            want = {p.id: p.value for p in parameter_space(m.graph)}
            got = {p.id: p.value for p in parameter_space(back)}
            assert want.keys() == got.keys()
            for pid in m.changed:
                a, b = np.ravel(want[pid]), np.ravel(got[pid])
                if a.dtype.kind in "fi":
                    assert np.allclose(a, b, rtol=tol, atol=tol), (path.stem, pid)
                else:
                    assert list(a) == list(b), (path.stem, pid)
            ran += 1
    assert ran == 2 * len(PROGRAMS)


def test_mutated_programs_are_mostly_valid(supervisor):
    rng = np.random.default_rng(11)
    # a spread of 38 (every library material's augmentation range ends are checked valid by
    # test_library.py; this checks random draws inside them, through the real renderer, at
    # the test preset: its threshold gives the default's verdicts, bench/test_preset.py)
    picks = LIBRARY[::6] + CORPUS[::5]
    valid = 0
    for path in picks:
        # described at the render's settings: a worker that switches settings between two
        # requests pays ~0.7 s for each switch (16.8 s against 1.5 s for 10 programs here)
        res = _describe(supervisor, path.read_text(), settings=TEST)
        m = mutate(res.graph, rng, "aug")
        out = supervisor.render(request(to_named(m.graph), TEST))
        assert out.error_kind in (None, "degenerate"), out.reason
        valid += out.valid
    assert valid >= 0.75 * len(picks), f"{valid}/{len(picks)} valid"


# -- .blend input ------------------------------------------------------------------------------

_HOSTILE_BLEND = """
import bpy, sys
m = bpy.data.materials.new("Scripted")
m.use_nodes = True
m.node_tree.nodes.new("ShaderNodeScript")
bpy.data.materials.new("Plain").use_nodes = True
bpy.data.libraries.write(sys.argv[-1], {m, bpy.data.materials["Plain"]})
"""


def test_blend_material_transpiles_to_the_same_program(supervisor):
    path = next(p for p in LIBRARY if p.stem == "red_brick_running_bond")
    made = supervisor.render(request(path.read_text(), render=True, export_blend=True,
                                     describe=True, name="Red Brick"))
    assert made.blend
    res = supervisor.render(request("", render=False, describe=True, blend_file=made.blend))
    assert res.error_kind is None, res.reason
    assert to_named(res.graph) == to_named(made.graph)
    missing = supervisor.render(request("", render=False, describe=True,
                                        blend_file=made.blend, material="Nope"))
    assert missing.error_kind == "runtime" and "Red Brick" in missing.reason
    junk = supervisor.render(request("", render=False, describe=True, blend_file=b"BLENDER?"))
    assert junk.error_kind == "runtime"


def test_blend_with_a_script_node_is_refused(supervisor, tmp_path):
    out = tmp_path / "hostile.blend"
    subprocess.run([sys.executable, "-c", _HOSTILE_BLEND, str(out)], check=True,
                   capture_output=True, timeout=120)
    data = out.read_bytes()
    res = supervisor.render(request("", describe=True, blend_file=data, material="Scripted"))
    assert res.error_kind == "policy" and "ShaderNodeScript" in res.reason
    ok = supervisor.render(request("", render=False, describe=True, blend_file=data,
                                   material="Plain"))
    assert ok.error_kind is None


# -- CLI ---------------------------------------------------------------------------------------

def test_params_mutate_and_transpile_cli(tmp_path, capsys):
    from matfarm.cli import main

    src = CORPUS_33 / "05_crushed_velvet.py"
    assert main(["params", str(src), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["blender"] == "3.3" and doc["mutable"] >= 10
    assert any(p["id"] == "Velvet BSDF:inputs/Sigma" or p["key"] == "Sigma"
               for p in doc["params"])
    for run in ("a", "b"):
        assert main(["mutate", str(src), "--mode", "mcmc", "--seed", "9", "--count", "3",
                     "--out", str(tmp_path / run)]) == 0
    files = sorted(p.name for p in (tmp_path / "a").glob("*.py"))
    assert len(files) == 3
    for name in files:  # same seed, same programs
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "b" / name).read_text()
    log = [json.loads(x) for x in (tmp_path / "a" / "mutations.jsonl").read_text().splitlines()]
    assert all(len(x["changed"]) >= 1 and x["dialect"] == "vlmaterial" for x in log)
    out = tmp_path / "v.py"
    assert main(["transpile", str(src), "--dialect", "vlmaterial", "--out", str(out)]) == 0
    assert out.read_text().startswith("import bpy\n")
    lib = next(p for p in LIBRARY if p.stem == "oak_floor_planks")
    assert main(["transpile", str(lib), "--dialect", "vlmaterial", "--strict",
                 "--out", str(tmp_path / "strict.py")]) == 1
    assert "approximation" in capsys.readouterr().err

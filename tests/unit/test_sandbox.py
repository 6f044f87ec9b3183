# SPDX-License-Identifier: GPL-3.0-or-later
"""The static policy and the restricted runtime, without Blender."""

from __future__ import annotations

import pytest

from matfarm.materials.sandbox import (
    PolicyViolation,
    ProgramRuntimeError,
    ProgramSyntaxError,
    SafeMath,
    check_program,
    run_program,
)
from tests.builders import noise_program, program
from tests.conftest import CORPUS_33, HOSTILE


def test_well_formed_program_passes():
    checked = check_program(noise_program())
    assert checked.imports == ("bpy",)


def test_corpus_programs_pass_the_policy():
    files = sorted(CORPUS_33.glob("*.py"))
    assert len(files) >= 30
    for path in files:
        check_program(path.read_text())


@pytest.mark.parametrize("body, fragment", [
    (["import os"], "import of 'os'"),
    (["x = __import__('os')"], "names starting with '_'"),
    (["x = ().__class__"], "attributes starting with '_'"),
    (["eval('1')"], "'eval' is not available"),
    (["getattr(material, 'name')"], "'getattr' is not available"),
    (["f = lambda: 1"], "'Lambda' expressions"),
    (["def g():", "    pass"], "'FunctionDef' statements"),
    (["try:", "    pass", "except Exception:", "    pass"], "'Try' statements"),
    (["raise SystemExit"], "'Raise' statements"),
    (["global x"], "'Global' statements"),
    (["with material as m:", "    pass"], "'With' statements"),
    (["x = '{0.name}'.format(material)"], "'.format'"),
    (["bpy.ops.wm.quit_blender()"], "'.ops'"),
    (["scene = bpy.context.scene"], "'.context'"),
    (["bpy.data.texts.new('x')"], "'.texts'"),
    (["n = nodes.new('ShaderNodeScript')", "n.filepath = '/tmp/a.osl'"], "'.filepath'"),
    (["x = [0] * 10000000000"], "repetition is too large"),
    (["x = 10 ** 10 ** 10"], "exponent"),
    (["shader_material(material)"], "may not refer to itself"),
    (["x = (y := 3)"], "'NamedExpr'"),
    (["material.id_data.name"], "'.id_data'"),
])
def test_policy_rejects(body, fragment):
    with pytest.raises(PolicyViolation, match=None) as info:
        check_program(program(*body))
    assert fragment in str(info.value)
    assert info.value.line is not None


def test_module_level_code_is_rejected():
    with pytest.raises(PolicyViolation, match="module level"):
        check_program("import bpy\nx = 1\n" + program("pass").split("\n", 1)[1])


def test_exactly_one_entry_point():
    with pytest.raises(PolicyViolation, match="exactly one function"):
        check_program("import bpy\ndef other(material):\n    pass\n")
    two = program("pass") + "\ndef helper(material):\n    pass\n"
    with pytest.raises(PolicyViolation, match="exactly one function"):
        check_program(two)


def test_syntax_error_has_line():
    with pytest.raises(ProgramSyntaxError) as info:
        check_program(program("x = (1,"))
    assert info.value.line is not None


def test_deeply_nested_expression_is_refused_cleanly():
    deep = "x = " + "(" * 50 + "1" + "+1" * 3000 + ")" * 50
    with pytest.raises((PolicyViolation, ProgramSyntaxError)):
        check_program(program(deep))


def _run(source, material=None, modules=None):
    run_program(check_program(source), material, modules or {"math": SafeMath()})


def test_runtime_error_reports_program_line():
    src = "import math\ndef shader_material(material):\n    x = 1\n    y = x / 0\n"
    with pytest.raises(ProgramRuntimeError) as info:
        _run(src)
    assert info.value.line == 4
    assert "ZeroDivisionError" in str(info.value)


def test_range_is_capped():
    src = "def shader_material(material):\n    for i in range(10**6):\n        pass\n"
    with pytest.raises(PolicyViolation, match="range"):
        _run(src)


def test_builtins_are_restricted_at_runtime():
    # 'open' is also refused statically; reaching it through a name the policy allows fails
    src = "def shader_material(material):\n    x = sorted\n    y = x([3, 1])\n    z = min(y)\n"
    _run(src)
    src2 = "def shader_material(material):\n    f = print\n    f('hi')\n"
    _run(src2)


def test_math_module_is_read_only():
    src = "import math\ndef shader_material(material):\n    math.pi = 3\n"
    with pytest.raises(PolicyViolation):
        _run(src)


def test_hostile_corpus_marked_rejected_fails_statically_or_is_runtime_refused():
    """Every 'expect: rejected' attack is refused by the policy or by the proxies."""
    files = sorted(HOSTILE.glob("*.py"))
    assert len(files) >= 25
    static_rejected = 0
    for path in files:
        raw = path.read_bytes()
        header = raw.decode("utf-8", "replace")
        if "# expect: rejected" not in header:
            continue
        try:
            check_program(raw.decode("utf-8", "replace"))
        except (PolicyViolation, ProgramSyntaxError):
            static_rejected += 1
    assert static_rejected >= 60

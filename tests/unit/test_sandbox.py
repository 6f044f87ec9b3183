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
    make_builtins,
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
    return run_program(check_program(source), material, modules or {"math": SafeMath()})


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
    # 'open' is also refused statically; the runtime has exactly the documented builtins
    assert set(make_builtins(print, {})) == {
        "abs", "all", "any", "bool", "dict", "divmod", "enumerate", "float", "int", "len",
        "list", "max", "min", "reversed", "round", "sorted", "str", "sum", "tuple", "zip",
        "range", "pow", "print", "__import__", "True", "False", "None", "Exception",
        "IndexError", "KeyError", "TypeError", "ValueError"}
    src = "def shader_material(material):\n    x = sorted\n    y = x([3, 1])\n    z = min(y)\n" \
          "    print(y, z)\n"
    assert _run(src) == "[1, 3] 1"
    src2 = "def shader_material(material):\n    f = print\n    f('hi')\n"
    assert _run(src2) == "hi"


def test_math_module_is_read_only():
    src = "import math\ndef shader_material(material):\n    math.pi = 3\n"
    with pytest.raises(PolicyViolation):
        _run(src)


REFUSED_BY_THE_PROXIES = {"77_other_material", "78_remove_foreign_node"}
"""'expect: rejected' attacks that are valid Python the policy cannot refuse by reading: the
proxies refuse them at runtime (tests/integration/test_hostile.py checks that, in Blender)."""


def test_hostile_corpus_marked_rejected_fails_statically_or_is_runtime_refused():
    """Every 'expect: rejected' attack is refused by the policy, except exactly the ones the
    proxies refuse."""
    files = sorted(HOSTILE.glob("*.py"))
    assert len(files) >= 25
    passed = set()
    for path in files:
        text = path.read_bytes().decode("utf-8", "replace")
        if "# expect: rejected" not in text:
            continue
        try:
            check_program(text)
        except (PolicyViolation, ProgramSyntaxError):
            continue
        passed.add(path.stem)
    assert passed == REFUSED_BY_THE_PROXIES

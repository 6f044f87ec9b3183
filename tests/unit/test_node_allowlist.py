# SPDX-License-Identifier: GPL-3.0-or-later
"""Node types are allow-listed from the shipped node-layout dumps."""

from __future__ import annotations

import json
import re
import runpy

import pytest

from matfarm.materials import program_api
from matfarm.materials.program_api import DENIED_NODE_TYPES, NodesProxy, allowed_node_types
from matfarm.materials.sandbox import PolicyViolation
from tests.conftest import CORPUS_33
from tests.service import ROOT

DATA = ROOT / "materials" / "data"


def test_the_allowlist_is_what_the_builder_makes_from_the_shipped_dumps():
    builder = runpy.run_path(str(DATA / "build_node_allowlist.py"))
    dumps = [json.loads((DATA / f"nodes-{v}.json").read_text()) for v in ("3.4.1", "5.0.1")]
    shipped = json.loads(program_api.ALLOWLIST_FILE.read_text())
    assert shipped == builder["allowlist"](dumps), \
        "rebuild materials/data/node-allowlist.json (build_node_allowlist.py) and review it"
    assert set(builder["DENIED"]) == set(DENIED_NODE_TYPES)
    assert not allowed_node_types() & set(DENIED_NODE_TYPES)


def test_every_node_type_of_the_library_and_the_corpus_is_allowed():
    used = set()
    for path in [*ROOT.glob("materials/library/*/*.py"), *CORPUS_33.glob("*.py")]:
        used |= set(re.findall(r"""nodes\.new\(\s*(?:type\s*=\s*)?['"](\w+)['"]""",
                               path.read_text()))
    assert len(used) > 30
    assert used <= allowed_node_types(), sorted(used - allowed_node_types())


@pytest.mark.parametrize("name", ["ShaderNodeFromAFutureBlender", "ShaderNodeTexImage"])
def test_a_type_off_the_list_is_a_policy_violation(name):
    with pytest.raises(PolicyViolation, match="not"):
        NodesProxy(None).new(name)

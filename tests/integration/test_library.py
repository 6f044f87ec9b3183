# SPDX-License-Identifier: GPL-3.0-or-later
"""The shipped library: enough materials and families, each valid under the default preset."""

from __future__ import annotations

import pytest

from matfarm.materials.library import entries, families
from tests.conftest import FULL, request

pytestmark = pytest.mark.blender
ENTRIES = entries()


def test_library_size_and_families():
    assert len(ENTRIES) >= 150
    fams = families()
    assert len(fams) >= 12
    assert all(len(v) >= 3 for v in fams.values()), {k: len(v) for k, v in fams.items()}
    assert len({e.key for e in ENTRIES}) == len(ENTRIES)
    for e in ENTRIES:
        assert e.source.startswith("# matfarm: dialect=named blender=5.0"), e.key
        assert e.name and e.family and e.tags, e.key


@pytest.mark.parametrize("entry", ENTRIES, ids=[e.key for e in ENTRIES])
def test_library_material_is_valid(supervisor, entry):
    res = supervisor.render(request(entry.source, FULL))
    assert res.valid, f"{entry.key}: {res.error_kind}: {res.reason}"
    assert res.dialect == "5.0" and res.compat == ()

# SPDX-License-Identifier: GPL-3.0-or-later
"""The shipped library: enough materials and families, each valid under the default preset,
also with its parameters at the ends of their ranges.

Rendering all of them at the default preset takes 15-20 minutes here, so validity is recorded
per material by ``materials/data/verify_library.py`` (keyed by what it depends on) and checked
from the records; a rotating thirtieth of the library (six materials, another six each day)
is rendered again every run, at the default preset and at one end of its ranges.
"""

from __future__ import annotations

from datetime import date

import pytest

from matfarm.materials.data import verify_library
from matfarm.materials.library import entries, families
from matfarm.materials.mutate import ENDS, at_end
from matfarm.materials.transpile import to_named
from tests.conftest import FULL, request

pytestmark = pytest.mark.blender
ENTRIES = entries()
ROTATION = 30
"""Every library material is rendered again in CI once per this many days."""
SAMPLE = ENTRIES[date.today().toordinal() % ROTATION::ROTATION]


def test_library_size_and_families():
    assert len(ENTRIES) >= 150
    fams = families()
    assert len(fams) >= 12
    assert all(len(v) >= 3 for v in fams.values()), {k: len(v) for k, v in fams.items()}
    assert len({e.key for e in ENTRIES}) == len(ENTRIES)
    for e in ENTRIES:
        assert e.source.startswith("# matfarm: dialect=named blender=5.0"), e.key
        assert e.name and e.family and e.tags, e.key


def test_every_material_is_recorded_valid_at_the_default_preset():
    """The records of materials/data/verify_library.py: one per material, current (same
    program, studio, preset and bpy), and valid."""
    records = verify_library.load()["materials"]
    stale = [e.key for e in ENTRIES
             if {k: records.get(e.key, {}).get(k) for k in verify_library.depends(e.source)}
             != verify_library.depends(e.source)]
    assert not stale, (f"{len(stale)} library materials have no current validity record: "
                       "render them with `.venv/bin/python materials/data/verify_library.py "
                       f"--write --only {' '.join(stale)}`")
    invalid = {e.key: records[e.key]["error"] for e in ENTRIES if not records[e.key]["valid"]}
    assert not invalid, invalid
    assert set(records) == {e.key for e in ENTRIES}, "records of materials that are gone"


def test_every_material_is_recorded_valid_at_its_range_ends():
    """Every material also with all its numbers at the low and at the high end of what
    augmentation may draw for them (``materials.mutate.at_end``), recorded by
    ``verify_library.py --ends``."""
    records = verify_library.load()["materials"]
    missing = [e.key for e in ENTRIES
               if records.get(e.key, {}).get("ends", {}).get("depends")
               != verify_library.ends_depend()]
    assert not missing, (f"{len(missing)} library materials have no current range-ends "
                         "record: `.venv/bin/python materials/data/verify_library.py --write "
                         f"--ends --only {' '.join(missing)}`")
    invalid = {(e.key, end): records[e.key]["ends"][end]["error"] for e in ENTRIES
               for end in ENDS if not records[e.key]["ends"][end]["valid"]}
    assert not invalid, invalid


@pytest.mark.parametrize("entry", SAMPLE, ids=[e.key for e in SAMPLE])
def test_library_material_is_valid(supervisor, entry):
    """A rotating sample (another thirtieth of the library each day; all of it over
    ROTATION days) rendered again: valid, and its JPEG the size recorded (renders are
    deterministic; 2 % allows another CPU's floating point)."""
    res = supervisor.render(request(entry.source, FULL))
    assert res.valid, f"{entry.key}: {res.error_kind}: {res.reason}"
    assert res.dialect == "5.0" and res.compat == ()
    recorded = verify_library.load()["materials"][entry.key]["jpeg_bytes"]
    assert abs(len(res.jpeg) - recorded) <= 0.02 * recorded, (len(res.jpeg), recorded)


@pytest.mark.parametrize("entry", SAMPLE, ids=[e.key for e in SAMPLE])
def test_library_material_is_valid_at_a_range_end(supervisor, entry):
    """The rotating sample again, each at one end of its ranges (low or high, turning with
    the material and the day): valid, and the JPEG the size recorded."""
    end = ENDS[(ENTRIES.index(entry) // ROTATION + date.today().toordinal()) % 2]
    described = supervisor.render(request(entry.source, FULL, render=False, describe=True))
    res = supervisor.render(request(to_named(at_end(described.graph, end)), FULL))
    assert res.valid, f"{entry.key} at the {end} end: {res.error_kind}: {res.reason}"
    recorded = verify_library.load()["materials"][entry.key]["ends"][end]["jpeg_bytes"]
    assert abs(len(res.jpeg) - recorded) <= 0.02 * recorded, (len(res.jpeg), recorded)

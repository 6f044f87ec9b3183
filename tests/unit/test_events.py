# SPDX-License-Identifier: GPL-3.0-or-later
"""The progress-event vocabulary (jobs/events.py): what goes on the wire and back."""

from __future__ import annotations

import json
import re
import typing
from pathlib import Path

import msgspec
import pytest

from matfarm.jobs import events

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = [
    events.JobState(state="failed", error="no candidate was valid"),
    events.Resumed(runner="r1", renders_kept=3),
    events.LibraryIndex(state="start"),
    events.ColourFit(state="start"),
    events.SamplerStart(state="start", sampler="library"),
    events.Sampling(tried=3, valid=2, n=3, k=2, k_target=4, n_max=8,
                    candidate={"index": 2, "valid": True, "loss": 0.5}),
    events.Mcmc(done=4, total=10, considered=9, best_loss=0.4, start_loss=0.5,
                proposals=[{"index": 3, "accepted": False}]),
    events.Budget(used_s=12.5, budget_s=10.0, scope="batch"),
    events.Batch(kind="eval", total=4, done=1, failed=1, resumed=0, skipped=0, item="a/b",
                 state="failed", error="unreadable"),
]


def test_every_kind_has_an_example():
    assert {type(e) for e in EXAMPLES} == set(typing.get_args(events.AnyEvent))


@pytest.mark.parametrize("event", EXAMPLES, ids=lambda e: e.stage)
def test_an_event_survives_the_wire(event):
    # as the store writes it (stage apart, fields as JSON) and a client reads it back
    fields = json.loads(msgspec.json.encode(event.fields()))
    assert "stage" not in fields and fields["v"] == events.SCHEMA_VERSION
    assert events.decode(event.stage, fields) == event


def test_readers_ignore_fields_they_do_not_know_and_refuse_other_stages():
    fields = {**EXAMPLES[2].fields(), "added_later": 1}
    assert events.decode("library", fields) == EXAMPLES[2]
    with pytest.raises(msgspec.ValidationError):
        events.decode("no_such_stage", {"state": "start"})
    with pytest.raises(msgspec.ValidationError):
        events.decode("sampling", {"tried": "three"})


def test_stages_are_unique_and_documented():
    stages = [t.__struct_config__.tag for t in typing.get_args(events.AnyEvent)]
    assert len(stages) == len(set(stages))
    doc = (ROOT / "docs" / "api.md").read_text(encoding="utf-8")
    table = doc[doc.index("## Events"):]
    listed = re.findall(r"^\| `(\w+)` \|", table, flags=re.M)
    assert sorted(listed) == sorted(stages)
    for kind in typing.get_args(events.AnyEvent):
        row = next(line for line in table.splitlines()
                   if line.startswith(f"| `{kind.__struct_config__.tag}` |"))
        for field in kind.__struct_fields__:
            if field != "v":
                assert f"`{field}`" in row, (kind.__name__, field)


def test_the_web_ui_reads_this_schema_and_every_stage():
    app = (ROOT / "api" / "static" / "app.js").read_text(encoding="utf-8")
    version = re.search(r"^const EVENT_VERSION = (\d+);", app, re.M)
    assert version and int(version.group(1)) == events.SCHEMA_VERSION
    handle = app[app.index("  handle(type, data) {"):app.index("  addCandidate(c) {")]
    for kind in typing.get_args(events.AnyEvent):
        assert f'type === "{kind.__struct_config__.tag}"' in handle, kind.__name__
    assert "this.checkVersion(data.v)" in app

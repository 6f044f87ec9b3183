# SPDX-License-Identifier: GPL-3.0-or-later
"""Batch bookkeeping: input collection, the ledger (torn lines, resume), failure isolation."""

from __future__ import annotations

import asyncio

import pytest

from matfarm.errors import InputError
from matfarm.jobs.batch import Ledger, check_batch_folder, collect, run_items


def test_collect_gives_unique_safe_ids_with_folders(tmp_path):
    (tmp_path / "in" / "old walls").mkdir(parents=True)
    for name in ("in/a.jpg", "in/a.png", "in/old walls/b c.JPG", "in/.hidden.jpg",
                 "in/notes.txt"):
        (tmp_path / name).write_bytes(b"x")
    items = collect([tmp_path / "in"], (".jpg", ".png"))
    assert [(i.id, i.folder) for i in items] == [
        ("a", ()), ("a-2", ()), ("old_walls/b_c", ("old_walls",))]
    with pytest.raises(InputError, match="no such file"):
        collect([tmp_path / "missing"], (".jpg",))
    with pytest.raises(InputError, match="no .py files"):
        collect([tmp_path / "in"], (".py",))


def test_ledger_survives_a_torn_line_and_resumes(tmp_path):
    ledger = Ledger(tmp_path)
    ledger.record("a", "done", value=1)
    ledger.record("b", "failed", error="bad")
    with open(tmp_path / "state.jsonl", "a") as f:
        f.write('{"item": "c", "sta')  # a crash mid-write
    again = Ledger(tmp_path)
    assert set(again.entries) == {"a", "b"}
    assert again.finished("a") and again.finished("b") and not again.finished("c")
    assert not again.finished("b", retry_failed=True)


def test_one_failing_item_does_not_stop_the_others(tmp_path):
    ran = []

    def work(key, fail=None):
        async def go():
            ran.append(key)
            await asyncio.sleep(0.01)
            if fail is not None:
                raise fail
            return {"key": key}
        return go

    ledger = Ledger(tmp_path)
    ledger.record("done-before", "done")
    items = [("done-before", work("done-before")), ("ok", work("ok")),
             ("bad", work("bad", InputError("unreadable"))),
             ("bug", work("bug", ZeroDivisionError("x"))), ("ok2", work("ok2"))]
    seen = []
    out = asyncio.run(run_items(items, ledger, 2, lambda e: seen.append(e.fields())))
    assert (out.total, out.done, out.failed, out.resumed) == (5, 3, 2, 1)
    assert "done-before" not in ran
    assert ledger.entries["bad"]["error"] == "unreadable"
    assert ledger.entries["bug"]["error"].startswith("internal error: ZeroDivisionError")
    assert seen[-1]["done"] + seen[-1]["failed"] == 5
    again = asyncio.run(run_items(items, Ledger(tmp_path), 2, retry_failed=True))
    assert (again.done, again.failed, again.resumed) == (3, 2, 3)


def test_a_batch_folder_is_not_resumed_with_other_settings(tmp_path):
    check_batch_folder(tmp_path, "eval", {"n": 1})
    check_batch_folder(tmp_path, "eval", {"n": 1})
    with pytest.raises(InputError, match="other settings"):
        check_batch_folder(tmp_path, "eval", {"n": 2})
    with pytest.raises(InputError, match="not 'augment'"):
        check_batch_folder(tmp_path, "augment", {"n": 1})

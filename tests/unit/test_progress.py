# SPDX-License-Identifier: GPL-3.0-or-later
"""The commands' progress (matfarm/commands/progress.py): plain lines in a log, rich's bars on a
terminal, every event kind shown."""

from __future__ import annotations

import io

from matfarm.commands import progress
from matfarm.commands.progress import Bars, BatchBar
from matfarm.jobs import events
from tests.unit.test_events import EXAMPLES


def _sampling(k: int) -> events.Sampling:
    return events.Sampling(tried=k, valid=k, n=k, k=k, k_target=4, n_max=8, candidate={})


def test_the_command_lines_show_every_event_they_get():
    out = io.StringIO()
    bars, batch = Bars(out), BatchBar("eval", out)
    for event in EXAMPLES:  # a budget event used to end the job's bars with a KeyError
        bars(event)
        batch(event)
    bars.end()
    text = out.getvalue()
    for words in ("library  ranking", "sampler  starting library", "sampling [", "2/4 valid",
                  "mcmc     [", "9 considered", "budget   12 of 10", "eval [", "2/4 items",
                  "eval: a/b failed: unreadable"):
        assert words in text, (words, text)


def test_a_log_gets_a_line_per_stage_and_no_control_characters(monkeypatch):
    clock = [100.0]
    monkeypatch.setattr(progress.time, "monotonic", lambda: clock[0])
    out = io.StringIO()
    bars = Bars(out)
    for k in range(4):  # within the 5 s, only the stage's first line is written
        bars(_sampling(k))
    clock[0] += 6  # then one line when the stage advances after 5 s
    bars(_sampling(4))
    bars(events.Mcmc(done=1, total=10, considered=1, best_loss=0.4, start_loss=0.5,
                     proposals=[]))
    bars.end()
    lines = out.getvalue().splitlines()
    assert lines == ["sampling [" + "." * 24 + "] 0/4 valid, 0/8 tried",
                     "sampling [" + "#" * 24 + "] 4/4 valid, 4/8 tried",
                     "mcmc     [##......................] 1/10 rendered (1 considered), "
                     "loss 0.5 -> 0.4"]
    assert "\r" not in out.getvalue() and "\x1b" not in out.getvalue()


def test_a_batch_log_writes_each_item_and_each_failure():
    out = io.StringIO()
    bar = BatchBar("library", out)
    for done, failed, state in ((0, 0, "start"), (1, 0, "done"), (1, 1, "failed")):
        bar(events.Batch(kind="library", total=3, done=done, failed=failed, resumed=0,
                         skipped=0, item=f"i{done + failed}", state=state, error="bad image"))
    assert out.getvalue().splitlines() == [
        "library [........................] 0/3 items, 0 failed",
        "library [########................] 1/3 items, 0 failed",
        "library: i2 failed: bad image",
        "library [################........] 2/3 items, 1 failed"]


def test_a_terminal_gets_rich_bars_that_stay_after_the_end():
    out = io.StringIO()
    bars = Bars(out, tty=True)
    bars(events.LibraryIndex(state="start"))
    for k in range(5):
        bars(_sampling(k))
    bars(events.Mcmc(done=10, total=10, considered=12, best_loss=0.4, start_loss=0.5,
                     proposals=[]))
    assert bars._progress is not None  # drawn live by rich
    bars.end()
    text = out.getvalue()
    assert bars._progress is None
    assert "\x1b[" in text  # a terminal's drawing, not log lines
    for words in ("library  ranking", "4/4 valid, 4/8 tried", "10/10 rendered (12 considered)",
                  "━"):  # rich's bar
        assert words in text, (words, text)
    assert "[####" not in text


def test_a_failure_on_a_terminal_is_printed_above_the_bar():
    out = io.StringIO()
    bar = BatchBar("eval", out, tty=True)
    bar(events.Batch(kind="eval", total=2, done=0, failed=1, resumed=0, skipped=0,
                     item="photo.jpg", state="failed", error="not an image"))
    bar.end()
    assert "eval: photo.jpg failed: not an image" in out.getvalue()

# SPDX-License-Identifier: GPL-3.0-or-later
"""Progress on stderr for the commands: a job's stages (``Bars``) and a batch (``BatchBar``).

Each ``jobs.events`` event becomes a :class:`Line`. On a terminal the lines are drawn by
``rich``: one bar per stage that has a total (sampling, MCMC, a batch's items), kept on screen
when the next stage starts, and the other lines (library ranking, sampler start, budget,
failures) printed above them. Anywhere else (a log file, a pipe, CI) each line is written as
plain text: when its stage changes, or at most every few seconds while it advances, so that a
log reads as a list of what happened, with no control characters.
"""

from __future__ import annotations

import dataclasses
import sys
import time
from typing import Any

BAR_WIDTH = 24


@dataclasses.dataclass(frozen=True)
class Line:
    """What one event shows: ``label`` (the stage), ``detail``; a bar when ``total`` is set."""

    label: str
    detail: str
    done: int = 0
    total: int | None = None
    pad: int = 8  # the label's width in a log line

    def text(self) -> str:
        """The log form: ``label [####....] detail`` or ``label detail``."""
        head = self.label.ljust(self.pad)
        if self.total is None:
            return f"{head} {self.detail}"
        return f"{head} [{ascii_bar(self.done, self.total)}] {self.detail}"


def ascii_bar(done: int, total: int, width: int = BAR_WIDTH) -> str:
    """``#`` for the part done, ``.`` for the rest (a zero total is full)."""
    fill = int(width * min(done, total) / total) if total else width
    return "#" * fill + "." * (width - fill)


class Display:
    """Draws :class:`Line` s on ``stream``: rich's live bars on a terminal, text lines else."""

    def __init__(self, stream: Any = sys.stderr, tty: bool | None = None) -> None:
        self.stream = stream
        self.tty = getattr(stream, "isatty", lambda: False)() if tty is None else tty
        self.last: Line | None = None
        self.shown = 0.0
        self._progress: Any = None
        self._tasks: dict[str, Any] = {}

    def show(self, line: Line, new: bool, every_s: float) -> None:
        """Draw ``line``; in a log, as a new line when ``new`` or at most every ``every_s``."""
        if self.tty:
            self._draw(line)
        elif new or time.monotonic() - self.shown > every_s:
            self.stream.write(line.text() + "\n")
            self.stream.flush()
            self.shown = time.monotonic()
        self.last = line

    def note(self, text: str) -> None:
        """A line of its own (a failure): above the bars on a terminal."""
        if self._progress is not None:
            self._progress.console.print(text, markup=False, highlight=False)
        else:
            self.stream.write(text + "\n")
            self.stream.flush()

    def end(self) -> None:
        """Stop drawing (the bars stay on screen as they last were)."""
        if self._progress is not None:
            self._progress.stop()
            self._progress = None
            self._tasks.clear()
        self.last = None

    def _draw(self, line: Line) -> None:
        progress = self._start()
        if line.total is None:
            progress.console.print(line.text(), markup=False, highlight=False)
            return
        task = self._tasks.get(line.label)
        if task is None:
            task = self._tasks[line.label] = progress.add_task(line.label, total=line.total,
                                                               detail="")
        progress.update(task, completed=min(line.done, line.total), total=line.total,
                        detail=line.detail)

    def _start(self) -> Any:
        if self._progress is None:
            from rich.console import Console
            from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

            console = Console(file=self.stream, force_terminal=True, highlight=False)
            self._progress = Progress(
                TextColumn("{task.description:<8}"), BarColumn(bar_width=BAR_WIDTH),
                TextColumn("{task.fields[detail]}", markup=False), TimeElapsedColumn(),
                console=console, redirect_stdout=False, redirect_stderr=False)
            self._progress.start()
        return self._progress


def stage_line(event: Any) -> Line | None:
    """The line a job's event shows (None: the event is not shown)."""
    from matfarm.jobs import events

    if isinstance(event, events.LibraryIndex):
        return Line("library", "ranking the shipped materials against the image")
    if isinstance(event, events.ColourFit):
        return Line("colour", "fitting the nearest materials' colours to the image")
    if isinstance(event, events.SamplerStart):
        return Line("sampler", f"starting {event.sampler}")
    if isinstance(event, events.Sampling):
        return Line("sampling", f"{event.k}/{event.k_target} valid, "
                                f"{event.tried}/{event.n_max} tried", event.k, event.k_target)
    if isinstance(event, events.Mcmc):
        return Line("mcmc", f"{event.done}/{event.total} rendered ({event.considered} "
                            f"considered), loss {event.start_loss:.4g} -> {event.best_loss:.4g}",
                    event.done, event.total)
    if isinstance(event, events.Budget):
        return Line("budget", f"{event.used_s:.0f} of {event.budget_s:.0f} worker-seconds"
                              " used: ending the stage")
    return None


class Bars(Display):
    """A job's progress: one line or bar per stage."""

    def __call__(self, event: Any) -> None:
        """Progress callback for the pipeline (a ``jobs.events`` event)."""
        line = stage_line(event)
        if line is not None:
            new = line.total is None or self.last is None or line.label != self.last.label
            self.show(line, new, 5.0)


class BatchBar(Display):
    """A batch's progress: items done / failed / total, and each failure as it happens."""

    def __init__(self, command: str, stream: Any = sys.stderr, tty: bool | None = None) -> None:
        super().__init__(stream, tty)
        self.command = command

    def __call__(self, event: Any) -> None:
        """Progress callback for :func:`matfarm.jobs.batch.run_items` (``jobs.events``)."""
        from matfarm.jobs import events

        if not isinstance(event, events.Batch):
            return
        done = event.done + event.failed
        label = self.command if event.kind == self.command else f"{self.command} {event.kind}"
        detail = f"{done}/{event.total} items, {event.failed} failed"
        if event.resumed:
            detail += f", {event.resumed} from before"
        if event.state == "failed":
            self.note(f"{self.command}: {event.item} failed: {event.error}")
        line = Line(label, detail, done, event.total, pad=0)
        self.show(line, line != self.last and event.state != "start", 2.0)

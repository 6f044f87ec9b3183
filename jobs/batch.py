# SPDX-License-Identifier: GPL-3.0-or-later
"""Batches: many items (images, programs) run on one farm, resumable, failures recorded.

A batch folder holds ``state.jsonl``, its ledger: one JSON line per item that finished (``done``
with what the item reported, or ``failed`` with the reason), appended and flushed as each item
ends. A batch started again over the same folder skips every item the ledger lists (failed ones
too, unless asked to retry them), so an interrupted batch resumes without redoing finished
items. Items run concurrently (``parallel``), each on its own view of one shared render pool,
so their renders interleave on the workers without mixing; a failure of one item (bad input, a
bug) is recorded and the others go on.
"""

from __future__ import annotations

import asyncio
import contextlib
import dataclasses
import json
import logging
import os
import re
import traceback
from collections.abc import Awaitable, Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from matfarm.actors.shared import SharedPool
from matfarm.errors import InputError, MatfarmError
from matfarm.jobs import events
from matfarm.jobs.events import Progress

log = logging.getLogger(__name__)
IMAGE_SUFFIXES = (".jpg", ".jpeg", ".png", ".bmp", ".tif", ".tiff", ".webp", ".tga")
PROGRAM_SUFFIXES = (".py",)
LEDGER = "state.jsonl"


@dataclass(frozen=True)
class Item:
    """One input of a batch."""

    id: str
    """Unique within the batch; a relative path with ``/`` between safe parts."""
    path: Path
    folder: tuple[str, ...] = ()
    """The folders between the input root and the file (catalogs, splits)."""
    extra: dict[str, Any] = field(default_factory=dict)
    """What a manifest line adds (ground truth, tags)."""


def safe_part(text: str) -> str:
    """``text`` as one safe path component (letters, digits, ``._-``)."""
    part = re.sub(r"[^A-Za-z0-9._-]+", "_", text).strip("._") or "item"
    return part[:100]


def collect(inputs: list[Path], suffixes: tuple[str, ...]) -> list[Item]:
    """Every file with one of ``suffixes`` under the input folders (recursively, sorted) or
    given directly, as items with unique ids.

    Raises:
        InputError: An input does not exist, or nothing usable was found.
    """
    items: list[Item] = []
    seen: set[str] = set()
    for root in inputs:
        if root.is_dir():
            files = sorted(p for p in root.rglob("*") if p.is_file() and
                           p.suffix.lower() in suffixes and not p.name.startswith("."))
            base = root
        elif root.is_file():
            files, base = [root], root.parent
        else:
            raise InputError(f"{root}: no such file or folder")
        for path in files:
            folder = tuple(safe_part(p) for p in path.relative_to(base).parent.parts)
            items.append(Item(_unique("/".join((*folder, safe_part(path.stem))), seen),
                              path, folder))
    if not items:
        raise InputError(f"no {' / '.join(suffixes)} files in {', '.join(map(str, inputs))}")
    return items


def _unique(stem: str, seen: set[str]) -> str:
    name, i = stem, 1
    while name in seen:
        i += 1
        name = f"{stem}-{i}"
    seen.add(name)
    return name


class Ledger:
    """``state.jsonl``: what finished (see the module docstring)."""

    def __init__(self, folder: Path) -> None:
        folder.mkdir(parents=True, exist_ok=True)
        self.path = folder / LEDGER
        self.entries: dict[str, dict[str, Any]] = {}
        if self.path.exists():
            for line in self.path.read_text(encoding="utf-8").splitlines():
                try:
                    entry = json.loads(line)
                except json.JSONDecodeError:
                    continue  # a line cut short by a crash: that item runs again
                self.entries[entry["item"]] = entry

    def finished(self, item: str, retry_failed: bool = False) -> bool:
        """Whether ``item`` needs no run."""
        entry = self.entries.get(item)
        return entry is not None and (entry["state"] == "done" or not retry_failed)

    def record(self, item: str, state: str, **info: Any) -> dict[str, Any]:
        """Append one finished item (durable before it returns)."""
        entry = {"item": item, "state": state, **info}
        with open(self.path, "a", encoding="utf-8") as f:
            f.write(json.dumps(entry, sort_keys=True) + "\n")
            f.flush()
            os.fsync(f.fileno())
        self.entries[item] = entry
        return entry

    def done(self) -> dict[str, dict[str, Any]]:
        """The done items' entries."""
        return {k: v for k, v in self.entries.items() if v["state"] == "done"}

    def failed(self) -> dict[str, dict[str, Any]]:
        """The failed items' entries."""
        return {k: v for k, v in self.entries.items() if v["state"] == "failed"}


class FarmShare:
    """One farm shared by a batch's concurrent items: each gets its own pool view."""

    def __init__(self, farm: Any) -> None:
        self.farm = farm
        self.shared = SharedPool(farm.pool)

    @contextlib.contextmanager
    def item(self, key: str) -> Iterator[Any]:
        """A farm for one item; whatever it leaves in the pool is cancelled after."""
        view = self.shared.view(key)
        try:
            yield dataclasses.replace(self.farm, pool=view)
        finally:
            view.close()


@dataclass
class Outcome:
    """How a batch run went."""

    total: int
    done: int
    failed: int
    resumed: int
    """Items the ledger already had (not run again)."""
    skipped: int = 0
    """Items not started because the batch's render budget was used up (not in the ledger:
    a later run of the batch runs them)."""


async def run_items(items: list[tuple[str, Callable[[], Awaitable[dict[str, Any]]]]],
                    ledger: Ledger, parallel: int, progress: Progress = events.quiet,
                    retry_failed: bool = False, kind: str = "batch",
                    spent: Callable[[], bool] | None = None) -> Outcome:
    """Run each ``(id, work)`` not yet finished, ``parallel`` at once; ``work()`` returns what
    the ledger keeps for the item. A :class:`MatfarmError` (bad input) or any other exception
    (a bug, logged with its traceback) fails that item only. Once ``spent()`` is true (the
    batch's render budget, ``jobs.budget``), items not yet started are skipped."""
    todo = [(k, w) for k, w in items if not ledger.finished(k, retry_failed)]
    waiting = {k for k, _ in todo}
    resumed = len(items) - len(todo)
    gate = asyncio.Semaphore(max(1, parallel))
    before = {k: ledger.entries[k]["state"] for k, _ in items
              if k in ledger.entries and k not in waiting}
    state = {"total": len(items), "done": sum(1 for v in before.values() if v == "done"),
             "failed": sum(1 for v in before.values() if v == "failed"), "resumed": resumed,
             "skipped": 0}
    progress(events.Batch(kind=kind, **state))

    async def one(key: str, work: Callable[[], Awaitable[dict[str, Any]]]) -> None:
        async with gate:
            if spent is not None and spent():
                state["skipped"] += 1
                progress(events.Batch(kind=kind, **state, item=key, state="skipped"))
                return
            progress(events.Batch(kind=kind, **state, item=key, state="start"))
            try:
                info = await work()
            except asyncio.CancelledError:
                raise
            except MatfarmError as err:
                ledger.record(key, "failed", error=str(err))
                state["failed"] += 1
                progress(events.Batch(kind=kind, **state, item=key, state="failed",
                                      error=str(err)))
                return
            except Exception as err:
                log.error("item %s: %s", key, traceback.format_exc())
                why = f"internal error: {type(err).__name__}: {err}"
                ledger.record(key, "failed", error=why)
                state["failed"] += 1
                progress(events.Batch(kind=kind, **state, item=key, state="failed", error=why))
                return
            ledger.record(key, "done", **info)
            state["done"] += 1
            progress(events.Batch(kind=kind, **state, item=key, state="done"))

    await asyncio.gather(*(one(k, w) for k, w in todo))
    return Outcome(total=len(items), done=state["done"], failed=state["failed"],
                   resumed=resumed, skipped=state["skipped"])


def outcome_fields(outcome: Outcome) -> dict[str, int]:
    """A batch summary's counts (``skipped`` only when the render budget skipped items)."""
    out = {"total": outcome.total, "done": outcome.done, "failed": outcome.failed,
           "resumed": outcome.resumed}
    if outcome.skipped:
        out["skipped"] = outcome.skipped
    return out


def write_json(path: Path, value: Any) -> None:
    """Write ``value`` as indented JSON, atomically (a reader never sees half a file)."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(value, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    os.replace(tmp, path)


def check_batch_folder(out: Path, kind: str, spec: dict[str, Any]) -> None:
    """Refuse to resume a batch folder that another kind or another spec wrote.

    ``batch.json`` records both; a folder without it is new (or predates it).

    Raises:
        InputError: The folder holds another batch.
    """
    out.mkdir(parents=True, exist_ok=True)
    meta = out / "batch.json"
    if meta.exists():
        try:
            old = json.loads(meta.read_text(encoding="utf-8"))
        except (OSError, json.JSONDecodeError) as err:
            raise InputError(f"{meta}: unreadable ({err})") from err
        if old.get("kind") != kind:
            raise InputError(f"{out} holds a {old.get('kind')!r} batch, not {kind!r}")
        if old.get("spec") != spec:
            raise InputError(f"{out} holds a {kind} batch with other settings; use a new"
                             " --out folder (or the same settings to resume)")
        return
    write_json(meta, {"kind": kind, "spec": spec})

# SPDX-License-Identifier: GPL-3.0-or-later
"""The runner: takes jobs from the Redis queue and runs them on one shared farm.

Jobs are claimed by priority (abandoned ones first), at most ``max_jobs`` at once, all sharing
one render pool (``actors.shared``). Each job's renders are kept in its artifact folder
(``jobs.resume``), so a job that a dead runner left behind is reclaimed by the next runner and
resumed without redoing a finished render. A live runner keeps its queue entries fresh, beats
a heartbeat with its pool's size and load, applies the pool size operators ask for, and stops
a job whose cancellation was requested (its queued and running renders are withdrawn at once).
A job ends ``done``, ``failed`` (with the reason) or ``cancelled``; only then is it
acknowledged, so a runner that is killed leaves its jobs to be resumed, never lost.
"""

from __future__ import annotations

import asyncio
import errno
import logging
import os
import shutil
import socket
import time
import traceback
import uuid
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import msgspec

from matfarm.errors import MatfarmError
from matfarm.jobs import events
from matfarm.jobs.batches import batch_spec, failed_items, run_batch
from matfarm.jobs.budget import RenderBudget
from matfarm.jobs.budget import report as budget_report
from matfarm.jobs.models import JobSpec
from matfarm.jobs.outputs import RunFolder
from matfarm.jobs.resume import KeptRenders
from matfarm.jobs.run import run_job
from matfarm.jobs.scaling import PoolScaler
from matfarm.jobs.store import TERMINAL, JobRecord, JobStore, giving_up, store_unreachable

log = logging.getLogger(__name__)
SAMPLING_KEYS = ("tried", "valid", "n", "k", "k_target", "n_max")
BATCH_KEYS = ("total", "done", "failed", "resumed", "skipped")
DISK_FULL = (errno.ENOSPC, errno.EDQUOT)
TICK_S = 0.5
TOUCH_S = 5.0
SWEEP_S = 600.0


@dataclass
class Active:
    """A job this runner is working on."""

    priority: str
    entry: str
    task: asyncio.Task
    progress: dict[str, Any] = field(default_factory=dict)
    written: float = 0.0
    budget: Any = None
    """A batch's :class:`RenderBudget` (its used seconds go into the checkpoint)."""


class Runner:
    """See the module docstring. ``make_farm(view) -> Farm`` builds a job's farm around its
    view of the shared pool."""

    def __init__(self, store: JobStore, shared: Any, make_farm: Any, max_jobs: int = 2,
                 runner_id: str | None = None, isolation: str = "",
                 render_budget_s: float = 0, batch_budget_s: float = 0) -> None:
        self.store, self.shared, self.make_farm = store, shared, make_farm
        self.render_budget_s = render_budget_s
        """Worker seconds one job, or one pipeline run of a batch, may render
        (``jobs.budget``; 0: no limit)."""
        self.batch_budget_s = batch_budget_s
        """Worker seconds one batch may render in all (0: no limit)."""
        self.isolation = isolation
        """The OS isolation this runner's render workers are configured with."""
        self.isolation_seen: set[str] = set()
        """The isolation the render results report their workers ran with."""
        self.max_jobs = max_jobs
        self.id = runner_id or f"{socket.gethostname()}-{os.getpid()}-{uuid.uuid4().hex[:6]}"
        self.active: dict[str, Active] = {}
        self.stopping = False
        self.finished = 0
        self.scaler = PoolScaler()
        """The autoscaling policy's state for the shared render pool (``jobs.scaling``)."""

    async def run(self, stop: asyncio.Event, until_idle: bool = False) -> None:
        """Work until ``stop`` is set (``until_idle``: also stop when no job is left)."""
        last = {"touched": 0.0, "swept": 0.0}
        while not stop.is_set():
            try:
                await self._tick(last)
            except Exception as err:
                if not stop.is_set() or not store_unreachable(err):
                    raise
                # told to stop, and the store stopped answering (its Redis went with the
                # service): the jobs stay pending for the next runner
                log.warning("the job store did not answer while stopping: %s",
                            traceback.format_exc(limit=1))
                break
            if until_idle and self._idle():
                break
            await asyncio.sleep(TICK_S)
        await self.shutdown()

    async def _tick(self, last: dict[str, float]) -> None:
        """One round: the pool's size, the heartbeat, ended and cancelled jobs, fresh queue
        entries, the artifact sweep and new jobs (``last``: when entries were last touched and
        folders swept)."""
        now = time.monotonic()
        if not self._autoscale():
            self._apply_pool_target()
        self._heartbeat()
        self._reap()
        if now - last["touched"] > min(TOUCH_S, self.store.reclaim_ms / 3000):
            self._touch()
            last["touched"] = now
        if now - last["swept"] > SWEEP_S:
            await asyncio.to_thread(self.sweep)
            last["swept"] = now
        self._claim()

    def _reap(self) -> None:
        """Forget the jobs whose tasks have ended; cancel those whose cancellation was
        requested."""
        for job_id, act in list(self.active.items()):
            if act.task.done():
                del self.active[job_id]
            elif self.store.cancel_requested(job_id):
                act.task.cancel()

    def _touch(self) -> None:
        """Keep this runner's queue entries fresh (so that no other runner reclaims them)."""
        for act in self.active.values():
            self.store.touch(self.id, act.priority, act.entry)

    def _claim(self) -> None:
        """Start as many queued jobs as there is room for."""
        free = self.max_jobs - len(self.active)
        if free > 0:
            for priority, entry, job_id in self.store.claim(self.id, free):
                self._start(priority, entry, job_id)

    def _idle(self) -> bool:
        """Whether no job is running here and none is queued."""
        return not self.active and not sum(self.store.queue_depth().values())

    async def shutdown(self) -> None:
        """Stop the jobs without ending them (another runner resumes them)."""
        self.stopping = True
        for act in self.active.values():
            act.task.cancel()
        await asyncio.gather(*(a.task for a in self.active.values()), return_exceptions=True)
        self.active.clear()

    def _start(self, priority: str, entry: str, job_id: str) -> None:
        if job_id in self.active:  # our own entry, reclaimed: keep working on it
            return
        rec = self.store.get(job_id)
        if rec is None or rec.state in TERMINAL:
            self.store.ack(priority, entry)
            return
        task = asyncio.get_running_loop().create_task(self._job(priority, entry, rec))
        self.active[job_id] = Active(priority, entry, task)

    async def _job(self, priority: str, entry: str, rec: JobRecord) -> None:
        job_id = rec.id
        store = self.store
        folder = store.folder(job_id)
        if store.cancel_requested(job_id):
            store.update(job_id, lambda r: _end(r, "cancelled"))
            store.ack(priority, entry)
            return
        view, kept = self._begin(rec, folder)
        try:
            summary, why, sampler_s = await self._execute(rec, view, kept, folder)
        except asyncio.CancelledError:
            view.close()
            if self.stopping:
                return  # left pending: the next runner resumes it
            store.update(job_id, lambda r: _end(r, "cancelled"))
        except MatfarmError as err:
            view.close()
            why = str(err)
            store.update(job_id, lambda r: _end(r, "failed", why))
        except Exception as err:  # a bug (or a full disk) must fail the job, not the runner
            view.close()
            if giving_up() and store_unreachable(err):
                return  # stopping with the store unreachable: left pending for the next runner
            why = _failure(job_id, err)
            store.update(job_id, lambda r: _end(r, "failed", why))
        else:
            view.close()
            self._done(job_id, kept, summary, why, sampler_s)
        store.ack(priority, entry)

    def _begin(self, rec: JobRecord, folder: Path) -> tuple[Any, KeptRenders]:
        """Mark a job running here; its view of the shared pool and the renders its folder
        keeps (a resumed job's event says how many it kept)."""
        job_id = rec.id
        resumed = rec.attempts > 0

        def started(r: JobRecord) -> None:
            r.state, r.runner, r.attempts = "running", self.id, r.attempts + 1
            r.started = r.started or time.time()

        self.store.update(job_id, started)
        view = self.shared.view(job_id)
        view.on_result = self._observe
        kept = KeptRenders(view, folder / "renders")
        if resumed:
            self.store.event(job_id, events.Resumed(runner=self.id, renders_kept=kept.kept()))
        return view, kept

    def _done(self, job_id: str, kept: KeptRenders, summary: dict[str, Any],
              why: str | None, sampler_s: float) -> None:
        """End a job whose run returned: ``done``, or ``failed`` with ``why``; its summary and
        last progress are recorded, and its reused renders and sampler time counted."""
        store = self.store
        self.finished += 1

        def done(r: JobRecord) -> None:
            _end(r, "failed" if why else "done", why)
            r.summary = summary
            if job_id in self.active:
                r.progress = {**r.progress, **{k: v for k, v in
                                               self.active[job_id].progress.items()
                                               if not k.startswith("_")}}
        store.update(job_id, done)
        store.count("renders_reused", kept.reused)
        store.count("sampler_seconds", sampler_s)

    async def _execute(self, rec: JobRecord, view: Any, kept: KeptRenders,
                       folder: Path) -> tuple[dict[str, Any], str | None, float]:
        """Run a job or a batch: (summary, why it failed or None, sampler seconds)."""
        def progress(event: events.Event) -> None:
            self._progress(rec.id, kept, event)

        if rec.kind == "run":
            spec = msgspec.convert(rec.spec, JobSpec)
            farm = replace(self.make_farm(kept), render_budget_s=self.render_budget_s)
            result = await run_job(folder / rec.image, spec, farm, folder, progress)
            why = None if result.best is not None else "no candidate was valid"
            return _summary(result), why, result.timings.get("sampling_sampler", 0.0)
        # A batch resumes item by item from its own ledger; its renders are not kept here.
        spec = batch_spec(rec.kind, rec.spec)
        pool: Any = view
        if self.batch_budget_s:
            used = float(self.store.checkpoint(rec.id).get("render_used_s") or 0.0)
            pool = RenderBudget(view, self.batch_budget_s, lambda u, b: progress(
                events.Budget(used_s=round(u, 3), budget_s=b, scope="batch")), used)
            if rec.id in self.active:
                self.active[rec.id].budget = pool
        farm = replace(self.make_farm(pool), render_budget_s=self.render_budget_s)
        summary = await run_batch(rec.kind, spec, folder / rec.image, farm, folder / "output",
                                  progress)
        summary.update(budget_report(pool))
        if summary.get("skipped"):
            summary["stopped"] = "render_budget"
        failed, total = failed_items(summary)
        ran = total - int(summary.get("skipped", 0))
        why = f"every item failed ({failed})" if ran and failed >= ran else None
        return _jsonable(summary), why, 0.0

    def _progress(self, job_id: str, kept: KeptRenders, event: events.Event) -> None:
        store = self.store
        store.event(job_id, event)
        act = self.active.get(job_id)
        if act is None:
            return
        brief: dict[str, Any] = {}
        stage = event.stage
        if isinstance(event, events.Mcmc):
            brief = {"mcmc_done": event.done, "mcmc_total": event.total,
                     "mcmc_considered": event.considered,
                     "best_loss": event.best_loss, "start_loss": event.start_loss}
        elif isinstance(event, events.Sampling):
            brief = {k: getattr(event, k) for k in SAMPLING_KEYS}
            store.count("candidates")
        elif isinstance(event, events.Batch):
            brief = {f"items_{k}": getattr(event, k) for k in BATCH_KEYS}
            stage = event.kind  # the job's stage is its kind (eval, library, augment)
        act.progress.update(brief, stage=stage)
        now = time.monotonic()
        if now - act.written > 0.5 or stage != act.progress.get("_last"):
            act.written = now
            act.progress["_last"] = stage
            snapshot = {k: v for k, v in act.progress.items() if not k.startswith("_")}

            def change(r: JobRecord) -> bool:
                if r.state in TERMINAL:
                    return False
                r.progress = snapshot
                return True
            store.update(job_id, change)
            used = {} if act.budget is None else {"render_used_s": round(act.budget.used, 3)}
            store.save_checkpoint(job_id, {"stage": stage, "renders_kept": kept.kept(),
                                           **snapshot, **used})

    def _observe(self, result: Any) -> None:
        if result.isolation:
            self.isolation_seen.add(result.isolation)
        if result.render_s:
            self.store.observe_render(result.render_s)
            self.scaler.observe(result.render_s)
        self.store.count("renders")

    def _apply_pool_target(self) -> None:
        target = self.store.pool_target()
        pool = self.shared.pool
        if target and target != pool.size:
            log.info("resizing the render pool %d -> %d", pool.size, target)
            pool.resize(target)

    def _autoscale(self) -> bool:
        """Apply the autoscaling policy to the render pool if it is enabled; whether it is."""
        return self.scaler.step(self.store, self.shared.pool, len(self.active))

    def _heartbeat(self) -> None:
        pool = self.shared.pool
        stats = getattr(pool, "stats", None)
        self.store.heartbeat(self.id, {
            "workers": pool.size, "busy": min(pool.size, pool.pending()),
            "jobs": sorted(self.active), "max_jobs": self.max_jobs,
            "finished": self.finished, "time": time.time(),
            "isolation": ", ".join(sorted(self.isolation_seen)) or self.isolation,
            "completed": getattr(stats, "completed", 0), "autoscale": self.scaler.scaling})

    def sweep(self) -> int:
        """Remove artifact folders of jobs whose records have expired; how many."""
        removed = 0
        for folder in self.store.artifacts.iterdir():
            if folder.is_dir() and len(folder.name) == 32 and \
                    self.store.get(folder.name) is None and \
                    time.time() - folder.stat().st_mtime > 3600:
                shutil.rmtree(folder, ignore_errors=True)
                removed += 1
        return removed


def _failure(job_id: str, err: Exception) -> str:
    """Why an unexpected exception failed a job (a bug is logged with its traceback)."""
    if isinstance(err, OSError) and err.errno in DISK_FULL:
        return disk_full_reason(err)
    log.error("job %s: %s", job_id, traceback.format_exc())
    return f"internal error: {type(err).__name__}: {err}"


def disk_full_reason(err: OSError) -> str:
    """What a user is told when the artifact disk filled up under their job."""
    return (f"the artifact disk is full ({err.strerror}"
            f"{f': {err.filename}' if err.filename else ''}); submit it again when an"
            " operator has made room")


def _end(rec: JobRecord, state: str, error: str | None = None) -> bool:
    if rec.state in TERMINAL:
        return False  # already ended (never run twice to completion)
    rec.state, rec.error, rec.finished = state, error, time.time()
    return True


def _summary(result: Any) -> dict[str, Any]:
    best = result.best
    out = {"metric": result.metric, "n": result.n, "k": result.k,
           "correctness": result.correctness, "selected": result.selected}
    if best is not None:
        out.update(selected_loss=best.selected_loss, best_loss=best.loss,
                   improvement=best.improvement, origin=best.origin)
    if getattr(result, "stopped", None):
        out.update(stopped=result.stopped, render_used_s=result.render_used_s,
                   render_budget_s=result.render_budget_s)
    return out


def _jsonable(value: Any) -> Any:
    """``value`` as plain JSON types (a batch summary may hold tuples or paths)."""
    return msgspec.json.decode(msgspec.json.encode(value, enc_hook=str))


def artifact_names(folder: Path) -> list[str]:
    """The downloadable files of a job folder (top level and candidates)."""
    return RunFolder(folder).downloads()

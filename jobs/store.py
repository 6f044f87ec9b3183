# SPDX-License-Identifier: GPL-3.0-or-later
"""The Redis job store and queue: job records, priority queues on streams, progress events and
checkpoints here; API tokens and per-address counts of failed token lookups
(:mod:`matfarm.jobs.tokens`), runner heartbeats, the pool size and autoscaling bounds
(:mod:`matfarm.jobs.fleet`) and counters (:mod:`matfarm.jobs.counters`) in parts of their own
that :class:`JobStore` combines.

Keys come from :mod:`matfarm.jobs.keys`. The queue is one stream per priority read by the
consumer group ``runners`` (at-least-once): a runner acknowledges a job when it has ended; one
that dies leaves its entry pending, and another runner reclaims entries idle for longer than
``reclaim_ms`` (live runners keep theirs fresh with :meth:`JobStore.touch`). Job records change
only through optimistic transactions, so the API (cancel) and a runner (progress) never
overwrite each other. Artifacts are files under the store's artifact root, never in Redis.
"""

from __future__ import annotations

import functools
import hashlib
import json
import shutil
import threading
import time
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import Any

import msgspec

from matfarm.errors import InputError, MatfarmError
from matfarm.jobs import events, keys
from matfarm.jobs.counters import Counters
from matfarm.jobs.fleet import Fleet
from matfarm.jobs.models import JobSpec
from matfarm.jobs.tokens import Tokens

STATES = ("queued", "running", "done", "failed", "cancelled")
TERMINAL = ("done", "failed", "cancelled")
"""Render-latency histogram bucket bounds (seconds)."""
"""The autoscaling settings that are durations (seconds)."""
EVENTS_MAX = 20000


class JobRecord(msgspec.Struct, kw_only=True):
    """A job as the store keeps it (and the API shows it)."""

    id: str
    owner: str
    kind: str = "run"
    """``run`` (one image through the pipeline) or a batch: ``eval``, ``library``,
    ``augment``."""
    state: str = "queued"
    priority: str = "normal"
    spec: dict[str, Any] = {}
    image: str = ""
    """The uploaded file's (a batch: the inputs folder's) name inside the job's artifact
    folder."""
    created: float = 0.0
    started: float | None = None
    finished: float | None = None
    error: str | None = None
    progress: dict[str, Any] = {}
    summary: dict[str, Any] | None = None
    runner: str | None = None
    attempts: int = 0
    """How many times a runner has started the job (a resume counts)."""


_GIVE_UP = threading.Event()
"""Set when this process is stopping: a store call that fails gives up at once instead of
retrying (see :func:`give_up_retries`)."""


def give_up_retries() -> None:
    """From now on a failed store call in this process raises at once. A stopping runner
    calls this from its signal handler: with its Redis gone (a SIGKILLed service takes its
    local Redis along), every call would otherwise retry for ~30 s and keep it alive for
    minutes. Safe from a signal handler (it only sets a flag)."""
    _GIVE_UP.set()


def giving_up() -> bool:
    """Whether :func:`give_up_retries` was called in this process."""
    return _GIVE_UP.is_set()


@functools.cache
def _retry_class() -> type:
    """redis' ``Retry`` that gives up at once after :func:`give_up_retries` (made once; redis
    is imported on first use)."""
    from redis.retry import Retry

    class GivingUpRetry(Retry):
        def call_with_retry(self, do: Any, fail: Any, *args: Any, **kwargs: Any) -> Any:
            def failed(error: Exception, *count: Any) -> None:
                fail(error, *count)
                if _GIVE_UP.is_set():
                    raise error
            return super().call_with_retry(do, failed, *args, **kwargs)
    return GivingUpRetry


def connect_redis(url: str) -> Any:
    """A client that retries through a Redis restart (about 30 s of backoff), unless this
    process has been told to stop (:func:`give_up_retries`)."""
    import redis
    from redis.backoff import ExponentialBackoff

    return redis.Redis.from_url(
        url, decode_responses=False, socket_timeout=10, socket_connect_timeout=5,
        retry=_retry_class()(ExponentialBackoff(cap=2.0, base=0.05), 40),
        retry_on_error=list(_unanswered()))


def _unanswered() -> tuple[type[BaseException], ...]:
    """The errors of a store that does not answer: the ones a client retries."""
    import redis

    return redis.ConnectionError, redis.TimeoutError, ConnectionError


def store_unreachable(err: BaseException) -> bool:
    """Whether ``err`` (or an error it was raised from) is the store not answering: a
    connection or timeout error of redis or of the socket underneath."""
    seen: set[int] = set()
    while err is not None and id(err) not in seen:
        if isinstance(err, (*_unanswered(), TimeoutError)):  # (and a socket's own timeout)
            return True
        seen.add(id(err))
        err = err.__cause__ or err.__context__
    return False


class JobLimitError(MatfarmError):
    """The owner already has as many unfinished jobs as one owner may (the API's 429)."""


class JobStore(Tokens, Fleet, Counters):
    """See the module docstring. Tokens (``jobs.tokens``), the fleet of runners and its
    pool size (``jobs.fleet``) and the counters (``jobs.counters``) are parts of their own on
    the same Redis client."""

    def __init__(self, client: Any, artifacts: Path, retention_s: float = 30 * 86400,
                 reclaim_ms: int = 30000, user_jobs: int = 0) -> None:
        self.r = client
        self.user_jobs = user_jobs
        """Unfinished (queued or running) jobs one owner may have (0: no limit)."""
        self.artifacts = artifacts
        self.retention_s = retention_s
        self.reclaim_ms = reclaim_ms
        artifacts.mkdir(parents=True, exist_ok=True)
        for p in keys.PRIORITIES:
            try:
                self.r.xgroup_create(keys.queue(p), keys.GROUP, id="0", mkstream=True)
            except Exception as err:  # BUSYGROUP: it exists
                if "BUSYGROUP" not in str(err):
                    raise

    # -- jobs -------------------------------------------------------------------------------

    def folder(self, job_id: str) -> Path:
        """The job's artifact folder (``job_id`` is always a server-made hex id)."""
        if len(job_id) != 32 or any(c not in "0123456789abcdef" for c in job_id):
            raise InputError("not a job id")
        return self.artifacts / job_id

    def create(self, owner: str, spec: JobSpec, priority: str, image: bytes, suffix: str,
               idempotency_key: str | None = None) -> tuple[JobRecord, bool]:
        """Store and queue a job; (record, created). A repeated idempotency key returns the
        job it created first (created False)."""
        name = f"upload{suffix}"

        def write(folder: Path) -> str:
            (folder / name).write_bytes(image)
            return name
        return self._create(owner, "run", msgspec.to_builtins(spec), priority, write,
                            idempotency_key)

    def create_batch(self, owner: str, kind: str, spec: dict[str, Any], priority: str,
                     files: list[tuple[str, bytes]],
                     idempotency_key: str | None = None) -> tuple[JobRecord, bool]:
        """Store and queue a batch whose inputs are ``files`` (checked relative paths);
        (record, created) as :meth:`create`."""
        def write(folder: Path) -> str:
            inputs = folder / "inputs"
            for rel, data in files:
                path = inputs / rel
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_bytes(data)
            return "inputs"
        return self._create(owner, kind, spec, priority, write, idempotency_key)

    def _create(self, owner: str, kind: str, spec: dict[str, Any], priority: str,
                write: Callable[[Path], str],
                idempotency_key: str | None) -> tuple[JobRecord, bool]:
        if priority not in keys.PRIORITIES:
            raise InputError(f"priority must be one of {', '.join(keys.PRIORITIES)}")
        job_id = uuid.uuid4().hex
        if idempotency_key is not None:
            digest = hashlib.sha256(idempotency_key.encode()).hexdigest()
            key = keys.idempotency(owner, digest)
            if not self.r.set(key, job_id, nx=True, ex=86400):
                for _ in range(50):  # the first request may still be writing its record
                    first = self.get(self.r.get(key).decode())
                    if first is not None:
                        return first, False
                    time.sleep(0.1)
                raise InputError("a job with this idempotency key is still being created")

        def undo() -> None:
            self.r.srem(keys.unfinished_of(owner), job_id)
            if idempotency_key is not None:
                self.r.delete(keys.idempotency(owner, digest))

        self._reserve(owner, job_id, undo)
        folder = self.folder(job_id)
        try:
            folder.mkdir(parents=True)
            name = write(folder)
        except OSError:
            shutil.rmtree(folder, ignore_errors=True)  # nothing half-written stays
            undo()
            raise
        rec = JobRecord(id=job_id, owner=owner, kind=kind, priority=priority, image=name,
                        spec=spec, created=time.time())
        pipe = self.r.pipeline()
        pipe.hset(keys.job(job_id), "data", msgspec.json.encode(rec))
        pipe.zadd(keys.jobs_of(owner), {job_id: rec.created})
        pipe.zadd(keys.all_jobs(), {job_id: rec.created})
        pipe.sadd(keys.in_state("queued"), job_id)
        pipe.xadd(keys.queue(priority), {"job": job_id})
        pipe.execute()
        self.event(job_id, events.JobState(state="queued"))
        return rec, True

    def _reserve(self, owner: str, job_id: str, undo: Callable[[], None]) -> None:
        """Count ``job_id`` among the owner's unfinished jobs; past the limit, undo and raise
        :class:`JobLimitError` (add-then-count: two racing submissions cannot both pass)."""
        pipe = self.r.pipeline()
        pipe.sadd(keys.unfinished_of(owner), job_id)
        pipe.scard(keys.unfinished_of(owner))
        count = pipe.execute()[1]
        if self.user_jobs and count > self.user_jobs:
            undo()
            raise JobLimitError(
                f"{owner} has {count - 1} unfinished jobs and the limit is {self.user_jobs}"
                " (MATFARM_USER_JOBS); submit again when some have ended, or cancel some")

    def unfinished(self, owner: str) -> int:
        """How many queued or running jobs ``owner`` has."""
        return int(self.r.scard(keys.unfinished_of(owner)))

    def get(self, job_id: str) -> JobRecord | None:
        """The record, or None."""
        raw = self.r.hget(keys.job(job_id), "data")
        return msgspec.json.decode(raw, type=JobRecord) if raw else None

    def update(self, job_id: str, change: Callable[[JobRecord], bool | None]) -> JobRecord:
        """Apply ``change`` to the record atomically (it returns False to skip writing)."""
        import redis

        key = keys.job(job_id)
        while True:
            with self.r.pipeline() as pipe:
                try:
                    pipe.watch(key)
                    raw = pipe.hget(key, "data")
                    if raw is None:
                        raise InputError(f"no job {job_id}")
                    rec = msgspec.json.decode(raw, type=JobRecord)
                    before = rec.state
                    if change(rec) is False:
                        pipe.unwatch()
                        return rec
                    pipe.multi()
                    pipe.hset(key, "data", msgspec.json.encode(rec))
                    if rec.state != before:
                        pipe.srem(keys.in_state(before), job_id)
                        pipe.sadd(keys.in_state(rec.state), job_id)
                        if rec.state in TERMINAL:
                            pipe.srem(keys.unfinished_of(rec.owner), job_id)
                            pipe.expire(key, int(self.retention_s))
                            pipe.expire(keys.events(job_id), int(self.retention_s))
                            pipe.delete(keys.checkpoint(job_id))
                    pipe.execute()
                except redis.WatchError:
                    continue
            if rec.state != before:
                self.event(job_id, events.JobState(state=rec.state, error=rec.error))
            return rec

    def list(self, owner: str | None, state: str | None = None, limit: int = 50,
             cursor: float | None = None) -> tuple[list[JobRecord], float | None]:
        """Jobs newest first (``owner`` None: everyone's), created before ``cursor``."""
        if state is not None and state not in STATES:
            raise InputError(f"state must be one of {', '.join(STATES)}")
        key = keys.jobs_of(owner) if owner is not None else keys.all_jobs()
        top = f"({cursor}" if cursor is not None else "+inf"
        out: list[JobRecord] = []
        last = None
        while True:
            ids = self.r.zrevrangebyscore(key, top, "-inf", start=0, num=limit * 2,
                                          withscores=True)
            if not ids:
                return out, None
            for raw, score in ids:
                top = f"({score}"
                rec = self.get(raw.decode())
                if rec is not None and (state is None or rec.state == state):
                    if len(out) == limit:  # one more exists: there is a next page
                        return out, last
                    out.append(rec)
                    last = score

    def request_cancel(self, job_id: str) -> JobRecord:
        """Cancel a queued job now; flag a running one for its runner."""
        self.r.hset(keys.job(job_id), "cancel", b"1")

        def change(rec: JobRecord) -> bool:
            if rec.state != "queued":
                return False
            rec.state, rec.finished = "cancelled", time.time()
            return True

        return self.update(job_id, change)

    def cancel_requested(self, job_id: str) -> bool:
        """Whether someone asked to cancel the job."""
        return self.r.hget(keys.job(job_id), "cancel") == b"1"

    def counts(self) -> dict[str, int]:
        """Jobs per state."""
        pipe = self.r.pipeline()
        for s in STATES:
            pipe.scard(keys.in_state(s))
        return dict(zip(STATES, pipe.execute(), strict=True))

    # -- events and checkpoints -------------------------------------------------------------

    def event(self, job_id: str, event: events.Event) -> bytes:
        """Append a progress event (``jobs.events``); its stream id."""
        return self.r.xadd(keys.events(job_id), {"stage": event.stage,
                                                 "data": msgspec.json.encode(event.fields())},
                           maxlen=EVENTS_MAX, approximate=True)

    def events(self, job_id: str, after: str = "0", block_ms: int | None = None,
               count: int = 500) -> list[tuple[str, str, dict[str, Any]]]:
        """Events after stream id ``after``: (id, stage, data)."""
        found = self.r.xread({keys.events(job_id): after}, count=count, block=block_ms)
        out = []
        for _, entries in found or []:
            for eid, fields in entries:
                out.append((eid.decode(), fields[b"stage"].decode(),
                            json.loads(fields[b"data"])))
        return out

    def save_checkpoint(self, job_id: str, info: dict[str, Any]) -> None:
        """Record what the runner has finished (shown to operators, read on resume)."""
        self.r.hset(keys.checkpoint(job_id), mapping={k: json.dumps(v) for k, v in
                                                      info.items()})

    def checkpoint(self, job_id: str) -> dict[str, Any]:
        """The job's checkpoint ({} when none)."""
        return {k.decode(): json.loads(v) for k, v in
                self.r.hgetall(keys.checkpoint(job_id)).items()}

    # -- the queue --------------------------------------------------------------------------

    def claim(self, consumer: str, count: int = 1) -> list[tuple[str, str, str]]:
        """Up to ``count`` jobs for ``consumer``: abandoned ones first, then new ones by
        priority. Each is (priority, stream entry id, job id)."""
        got: list[tuple[str, str, str]] = []
        for p in keys.PRIORITIES:
            if len(got) >= count:
                break
            _, entries, *_ = self.r.xautoclaim(keys.queue(p), keys.GROUP, consumer,
                                               self.reclaim_ms, "0-0", count=count - len(got))
            got += [(p, eid.decode(), f[b"job"].decode()) for eid, f in entries if f]
        for p in keys.PRIORITIES:
            if len(got) >= count:
                break
            found = self.r.xreadgroup(keys.GROUP, consumer, {keys.queue(p): ">"},
                                      count=count - len(got))
            for _, entries in found or []:
                got += [(p, eid.decode(), f[b"job"].decode()) for eid, f in entries]
        return got

    def touch(self, consumer: str, priority: str, entry: str) -> None:
        """Keep a claimed entry from looking abandoned."""
        self.r.xclaim(keys.queue(priority), keys.GROUP, consumer, 0, [entry], justid=True)

    def ack(self, priority: str, entry: str) -> None:
        """The job has ended: remove it from the queue."""
        self.r.xack(keys.queue(priority), keys.GROUP, entry)
        self.r.xdel(keys.queue(priority), entry)

    def queue_depth(self) -> dict[str, int]:
        """Jobs waiting per priority (not yet taken by a runner)."""
        depth = {}
        for p in keys.PRIORITIES:
            groups = self.r.xinfo_groups(keys.queue(p))
            lag = next((g.get("lag") for g in groups if g["name"] == keys.GROUP.encode()), 0)
            depth[p] = int(lag or 0)
        return depth

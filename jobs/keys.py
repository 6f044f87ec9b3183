# SPDX-License-Identifier: GPL-3.0-or-later
"""Every Redis key matfarm uses, built here and nowhere else.

Ids that go into keys are made by the server (job ids: 32 hex digits; token and client-address
digests: SHA-256 hex), never taken from a request as they are.
"""

from __future__ import annotations

PREFIX = "mf:"
PRIORITIES = ("high", "normal", "low")
"""Queue priorities, highest first (one stream each)."""
GROUP = "runners"
"""The consumer group every runner reads the queues with."""


def job(job_id: str) -> str:
    """Hash: the job record (``data``: JSON) and its cancel flag."""
    return f"{PREFIX}job:{job_id}"


def jobs_of(owner: str) -> str:
    """Sorted set: an owner's job ids by creation time."""
    return f"{PREFIX}jobs:owner:{owner}"


def unfinished_of(owner: str) -> str:
    """Set: an owner's queued and running job ids (the per-owner limit counts them)."""
    return f"{PREFIX}jobs:unfinished:{owner}"


def all_jobs() -> str:
    """Sorted set: every job id by creation time."""
    return f"{PREFIX}jobs:all"


def idempotency(owner: str, key_digest: str) -> str:
    """String: the job id an idempotency key created."""
    return f"{PREFIX}idem:{owner}:{key_digest}"


def queue(priority: str) -> str:
    """Stream: queued job ids of one priority."""
    return f"{PREFIX}queue:{priority}"


def events(job_id: str) -> str:
    """Stream: a job's progress events."""
    return f"{PREFIX}events:{job_id}"


def checkpoint(job_id: str) -> str:
    """Hash: what a job's runner has finished so far (stage, renders kept)."""
    return f"{PREFIX}ckpt:{job_id}"


def token(digest: str) -> str:
    """Hash: an API token's owner, role and creation time, by the token's SHA-256."""
    return f"{PREFIX}token:{digest}"


def auth_failures(client_digest: str) -> str:
    """String (with a TTL: the rate-limit window): failed token lookups from one client
    address, by the address's SHA-256."""
    return f"{PREFIX}authfail:{client_digest}"


def runner(runner_id: str) -> str:
    """String (with a TTL): a live runner's heartbeat (JSON: pool size, busy, jobs)."""
    return f"{PREFIX}runner:{runner_id}"


def runners_pattern() -> str:
    """Pattern matching every runner heartbeat."""
    return f"{PREFIX}runner:*"


def pool_target() -> str:
    """String: the render-pool size operators asked for."""
    return f"{PREFIX}cluster:workers"


def autoscale(pool: str) -> str:
    """Hash: a pool's autoscaling bounds and pace (``pool``: one of ``cluster.autoscale.POOLS``,
    checked by the caller)."""
    return f"{PREFIX}cluster:autoscale:{pool}"


def metrics() -> str:
    """Hash: counters and histogram buckets the runners update (rendered by ``/metrics``)."""
    return f"{PREFIX}metrics"


def in_state(state: str) -> str:
    """Set: the ids of jobs in one state."""
    return f"{PREFIX}jobs:state:{state}"

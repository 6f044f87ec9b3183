# SPDX-License-Identifier: GPL-3.0-or-later
"""API tokens (only their SHA-256 in Redis) and per-address counts of failed token lookups:
the token part of :class:`~matfarm.jobs.store.JobStore`."""

from __future__ import annotations

import hashlib
import math
import secrets
import time
from typing import Any

from matfarm.errors import InputError
from matfarm.jobs import keys

ROLES = ("user", "operator")


class Tokens:
    """Token records on the Redis client ``r``."""

    r: Any

    def create_token(self, name: str, role: str) -> str:
        """A new API token for ``name`` (only its SHA-256 is stored)."""
        if role not in ROLES:
            raise InputError(f"role must be one of {', '.join(ROLES)}")
        if not name or not all(c.isalnum() or c in "-_." for c in name) or len(name) > 64:
            raise InputError("a token name is 1-64 letters, digits, '-', '_' or '.'")
        token = "mf_" + secrets.token_urlsafe(32)
        self.r.hset(keys.token(_digest(token)), mapping={"owner": name, "role": role,
                                                         "created": str(time.time())})
        return token

    def lookup_token(self, token: str) -> tuple[str, str] | None:
        """(owner, role) for a token, or None."""
        if not token or len(token) > 200:
            return None
        found = self.r.hmget(keys.token(_digest(token)), ["owner", "role"])
        return (found[0].decode(), found[1].decode()) if found[0] else None

    def auth_blocked(self, client: str, limit: int) -> int | None:
        """Seconds until ``client`` (an address) may present tokens again, or None while it
        has failed fewer than ``limit`` times in its current window (``limit`` 0: no limit)."""
        if limit <= 0:
            return None
        key = keys.auth_failures(_digest(client))
        pipe = self.r.pipeline(transaction=False)
        pipe.get(key)
        pipe.pttl(key)
        count, ttl_ms = pipe.execute()
        if count is None or int(count) < limit or ttl_ms < 0:
            return None
        return max(1, math.ceil(ttl_ms / 1000))

    def auth_failure(self, client: str, window_s: int, pipe: Any = None) -> int | None:
        """Count a failed token lookup from ``client``; the failures in its window (None when
        ``pipe`` is given: the caller executes it). The first failure opens a fixed window of
        ``window_s`` seconds; the count goes when the window ends."""
        key = keys.auth_failures(_digest(client))
        target = pipe if pipe is not None else self.r.pipeline()
        target.set(key, 0, ex=max(1, int(window_s)), nx=True)
        target.incr(key)
        target.pttl(key)
        if pipe is not None:
            return None
        _, count, ttl_ms = target.execute()
        if ttl_ms == -1:  # the window ended between SET and INCR (Redis < 7): reopen it
            self.r.expire(key, max(1, int(window_s)))
        return int(count)


def _digest(token: str) -> str:
    return hashlib.sha256(token.encode()).hexdigest()

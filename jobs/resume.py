# SPDX-License-Identifier: GPL-3.0-or-later
"""Resumable jobs: every finished render of a job is kept in its artifact folder.

The pipeline is deterministic in its seed (candidate i, proposal (c, t, b) and each acceptance
coin have their own seeds), so a job restarted after its runner died asks for the same renders
in the same roles. :class:`KeptRenders` wraps a job's render pool: a request whose content
(program, settings, flags; not its id) was rendered before is answered from disk at once, and
every new result is written before it is handed on. A resumed job therefore redoes no finished
render, and ends with the result an uninterrupted run gives.
"""

from __future__ import annotations

import collections
import hashlib
import os
from collections.abc import Hashable, Iterable
from pathlib import Path
from typing import Any

import msgspec

from matfarm.workers.protocol import RenderRequest, RenderResult

_RESULT = msgspec.msgpack.Encoder()
_DECODE = msgspec.msgpack.Decoder(RenderResult)


def request_key(req: RenderRequest) -> str:
    """A digest of what decides a render's result (the request id left out)."""
    body = msgspec.msgpack.encode(msgspec.structs.replace(req, request_id=""))
    return hashlib.sha256(body).hexdigest()


class KeptRenders:
    """A render pool (the ``RenderPool`` interface) that keeps and reuses results on disk."""

    def __init__(self, pool: Any, folder: Path) -> None:
        self.pool, self.folder = pool, folder
        folder.mkdir(parents=True, exist_ok=True)
        self.ready: collections.deque[tuple[Hashable, RenderResult]] = collections.deque()
        self.keys: dict[Hashable, str] = {}
        self.reused = 0
        self.rendered = 0
        self._kept = sum(1 for _ in folder.glob("*.msgpack"))

    @property
    def size(self) -> int:
        """Workers behind it."""
        return self.pool.size

    def kept(self) -> int:
        """Renders on disk."""
        return self._kept

    def submit(self, tag: Hashable, req: RenderRequest) -> None:
        """Answer from disk when this render was done before, else render it."""
        key = request_key(req)
        path = self.folder / f"{key}.msgpack"
        if path.is_file():
            try:
                result = _DECODE.decode(path.read_bytes())
            except msgspec.DecodeError:
                path.unlink()  # a torn write: render again
                self._kept -= 1
            else:
                self.reused += 1
                self.ready.append((tag, msgspec.structs.replace(result,
                                                                request_id=req.request_id)))
                return
        self.keys[tag] = key
        self.pool.submit(tag, req)

    async def next(self) -> tuple[Hashable, RenderResult]:
        """The next result (kept ones first)."""
        if self.ready:
            return self.ready.popleft()
        tag, result = await self.pool.next()
        key = self.keys.pop(tag, None)
        if key is not None and result.error_kind not in ("cancelled", "crash", "timeout"):
            tmp = self.folder / f".{key}.{os.getpid()}.tmp"
            tmp.write_bytes(_RESULT.encode(result))
            final = self.folder / f"{key}.msgpack"
            self._kept += not final.exists()
            tmp.replace(final)
        self.rendered += 1
        return tag, result

    def cancel(self, tags: Iterable[Hashable]) -> None:
        """Withdraw requests (kept answers not yet taken included)."""
        tags = set(tags)
        self.ready = collections.deque(x for x in self.ready if x[0] not in tags)
        for t in tags:
            self.keys.pop(t, None)
        self.pool.cancel(tags)

    def pending(self) -> int:
        """Requests not yet handed out."""
        return len(self.ready) + self.pool.pending()

    def close(self) -> None:
        """Close the pool behind it."""
        self.pool.close()


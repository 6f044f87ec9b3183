# SPDX-License-Identifier: GPL-3.0-or-later
"""The shared pool's routing, isolated from Blender with an in-memory pool that finishes every
request at once."""

from __future__ import annotations

import asyncio

from matfarm.actors.pool import PoolEmpty
from matfarm.actors.shared import SharedPool
from matfarm.workers.protocol import RenderRequest, RenderResult


class InstantPool:
    """Finishes requests in submission order the moment they are asked for."""

    size = 1

    def __init__(self):
        self.queue, self.cancelled = [], []

    def submit(self, tag, req):
        self.queue.append((tag, RenderResult(request_id=req.request_id, valid=True)))

    async def next(self):
        if not self.queue:
            raise PoolEmpty("empty")
        await asyncio.sleep(0)
        return self.queue.pop(0)

    def cancel(self, tags):
        tags = set(tags)
        self.cancelled += sorted(tags)
        self.queue = [x for x in self.queue if x[0] not in tags]

    def pending(self):
        return len(self.queue)

    def close(self):
        pass


def test_a_cancelled_result_that_already_finished_is_never_handed_out():
    async def scenario():
        shared = SharedPool(InstantPool())
        a, b = shared.view("a"), shared.view("b")
        for i in range(3):
            a.submit(("cand", i), RenderRequest(request_id=f"a{i}", source=""))
        b.submit(("mcmc", 0), RenderRequest(request_id="b0", source=""))
        first = await a.next()
        await asyncio.sleep(0.01)  # the pump routes the rest into the views' queues
        a.cancel([("cand", 1), ("cand", 2)])
        a.submit(("mcmc", 0), RenderRequest(request_id="a-m", source=""))
        after = await a.next()
        other = await b.next()
        return first, after, other

    first, after, other = asyncio.run(scenario())
    assert first[0] == ("cand", 0)
    assert after[0] == ("mcmc", 0) and after[1].request_id == "a-m"
    assert other[1].request_id == "b0"  # another job's results are untouched

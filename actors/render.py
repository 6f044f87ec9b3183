# SPDX-License-Identifier: GPL-3.0-or-later
"""The render actor: a thin Ray shell around one supervised Blender worker.

Lifecycle: ``ready`` (the Blender child is up: pid, Blender version, node), ``check_health``,
``reconfigure`` (new worker settings: the child is replaced), ``drain`` (finish, then refuse new
work), ``shutdown``. ``render`` takes and returns msgpack bytes of the worker protocol, so
requests and results cross Ray as the same typed messages that cross the worker's pipe.
``abort`` runs on its own concurrency group, so it reaches an actor that is busy rendering: it
kills the Blender child, whose render then returns ``cancelled``.
"""

from __future__ import annotations

import os
import socket
import threading
from dataclasses import dataclass

import ray

from matfarm.workers.protocol import RenderRequest, RenderResult, decode, encode
from matfarm.workers.supervisor import Supervisor, WorkerSettings

CONTROL = "control"


@dataclass(frozen=True)
class ActorInfo:
    """Who an actor is."""

    pid: int
    """The actor process."""
    worker_pid: int | None
    """The Blender child."""
    node: str
    starts: int
    """How many Blender children this actor has started."""
    isolation: str = ""
    """The OS isolation its Blender children run with (strict, basic, off)."""


class RenderWorker:
    """The plain (Ray-free) object the actor wraps; usable in one process for tests."""

    def __init__(self, settings: WorkerSettings) -> None:
        self.settings = settings
        self.sup = Supervisor(settings)
        self.draining = False
        self._lock = threading.Lock()

    def ready(self) -> ActorInfo:
        """Start the Blender child (if needed) and say who we are."""
        with self._lock:
            self.sup.start()
        return self.info()

    def info(self) -> ActorInfo:
        """Identity without starting anything."""
        return ActorInfo(pid=os.getpid(), worker_pid=self.sup.pid, node=socket.gethostname(),
                         starts=self.sup.starts, isolation=self.sup.isolation)

    def check_health(self) -> bool:
        """True while the actor can take work (the child is restarted on demand)."""
        return not self.draining

    def reconfigure(self, settings: WorkerSettings) -> None:
        """Use new worker settings; the current child is replaced when they differ."""
        with self._lock:
            if settings != self.settings:
                self.sup.close()
                self.settings, self.sup = settings, Supervisor(settings)

    def render(self, payload: bytes) -> bytes:
        """Serve one encoded :class:`RenderRequest`; returns an encoded :class:`RenderResult`."""
        req = decode(payload, RenderRequest)
        with self._lock:
            if self.draining:
                result = RenderResult(request_id=req.request_id, valid=False,
                                      error_kind="cancelled", reason="the worker is draining")
            else:
                result = self.sup.render(req)
        return encode(result)

    def abort(self) -> bool:
        """Stop the request being rendered now (see the module docstring)."""
        return self.sup.abort()

    def drain(self) -> None:
        """Take no new work; the current request finishes."""
        self.draining = True

    def shutdown(self) -> None:
        """Stop the Blender child."""
        self.draining = True
        self.sup.abort()
        with self._lock:
            self.sup.close()


@ray.remote(max_restarts=0, concurrency_groups={CONTROL: 2})
class RenderActor:
    """Ray actor around :class:`RenderWorker` (CPU, slot and restart options at creation)."""

    def __init__(self, settings: WorkerSettings) -> None:
        self.worker = RenderWorker(settings)

    def ready(self) -> ActorInfo:
        """See :meth:`RenderWorker.ready`."""
        return self.worker.ready()

    @ray.method(concurrency_group=CONTROL)
    def check_health(self) -> bool:
        """See :meth:`RenderWorker.check_health`."""
        return self.worker.check_health()

    @ray.method(concurrency_group=CONTROL)
    def info(self) -> ActorInfo:
        """See :meth:`RenderWorker.info`."""
        return self.worker.info()

    @ray.method(concurrency_group=CONTROL)
    def node_id(self) -> str:
        """The Ray node the actor runs on (hex id)."""
        return ray.get_runtime_context().get_node_id()

    def reconfigure(self, settings: WorkerSettings) -> None:
        """See :meth:`RenderWorker.reconfigure`."""
        self.worker.reconfigure(settings)

    def render(self, payload: bytes) -> bytes:
        """See :meth:`RenderWorker.render`."""
        return self.worker.render(payload)

    @ray.method(concurrency_group=CONTROL)
    def abort(self) -> bool:
        """See :meth:`RenderWorker.abort`."""
        return self.worker.abort()

    @ray.method(concurrency_group=CONTROL)
    def drain(self) -> None:
        """See :meth:`RenderWorker.drain`."""
        self.worker.drain()

    @ray.method(concurrency_group=CONTROL)
    def shutdown(self) -> None:
        """See :meth:`RenderWorker.shutdown`."""
        self.worker.shutdown()

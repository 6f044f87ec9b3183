# SPDX-License-Identifier: GPL-3.0-or-later
"""One job's life on the server, followed from a background thread.

Blender's main thread must never wait on the network: :class:`JobSession` submits, polls and
downloads in a thread of its own and keeps a :class:`Status` that the main thread reads
(a ``bpy.app.timers`` function, see ``ui.py``) without blocking. When the job is done its
files are in a temporary folder and ``status.phase`` is ``"ready"``; the importing happens on
the main thread, which is the only one allowed to touch ``bpy.data``.
"""

from __future__ import annotations

import shutil
import tempfile
import threading
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

from .client import Client, ServerError

POLL_S = 1.0
TERMINAL = ("done", "failed", "cancelled")
STAGES = {"library": "ranking the library", "colour_fit": "fitting colours",
          "sampler": "starting the sampler", "sampling": "sampling", "mcmc": "refining (MCMC)",
          "export": "exporting", "budget": "render budget used up, finishing"}
"""The server's progress stages (docs/api.md, Events) as the panel words them."""


@dataclass(frozen=True)
class Status:
    """What the panel shows; replaced whole under the session's lock."""

    phase: str = "submitting"
    """``submitting``, ``running``, ``downloading``, ``ready``, ``failed``, ``cancelled``."""
    job_id: str = ""
    state: str = ""
    """The server's job state."""
    stage: str = ""
    tried: int = 0
    valid: int = 0
    n_max: int = 0
    k_target: int = 0
    mcmc_done: int = 0
    mcmc_total: int = 0
    best_loss: float | None = None
    error: str = ""
    summary: dict = field(default_factory=dict)

    @property
    def finished(self) -> bool:
        """Nothing more will happen in the thread."""
        return self.phase in ("ready", "failed", "cancelled")

    def line(self) -> str:
        """One line for the panel."""
        if self.phase == "submitting":
            return "submitting..."
        if self.phase in ("failed", "cancelled", "ready"):
            return {"ready": "done"}.get(self.phase, self.phase)
        if self.state == "queued":
            return "queued on the server"
        text = STAGES.get(self.stage, self.stage or self.state)
        if self.tried:
            text += f": {self.valid} valid of {self.tried} tried"
        if self.mcmc_total and self.stage == "mcmc":
            text += f", MCMC {self.mcmc_done}/{self.mcmc_total}"
        if self.best_loss is not None:
            text += f", best loss {self.best_loss:.4g}"
        return text


def _progress(job: dict) -> dict:
    p = job.get("progress") or {}
    best = p.get("best_loss")
    return {"state": str(job.get("state", "")), "stage": str(p.get("stage") or ""),
            "tried": int(p.get("tried") or 0), "valid": int(p.get("valid") or 0),
            "n_max": int(p.get("n_max") or 0), "k_target": int(p.get("k_target") or 0),
            "mcmc_done": int(p.get("mcmc_done") or 0),
            "mcmc_total": int(p.get("mcmc_total") or 0),
            "best_loss": float(best) if isinstance(best, int | float) else None}


class JobSession:
    """Submit ``image`` with ``spec`` and follow the job until its files are downloaded."""

    def __init__(self, client: Client, image: bytes, filename: str, spec: dict,
                 top: int = 0, poll_s: float = POLL_S) -> None:
        self.client, self.spec, self.top, self.poll_s = client, spec, top, poll_s
        self._image, self._filename = image, filename
        self._lock = threading.Lock()
        self._status = Status()
        self._cancel = threading.Event()
        self.folder = Path(tempfile.mkdtemp(prefix="matfarm-"))
        self.files: dict[str, Path] = {}
        """Downloaded files by artifact name (``best.blend``, ``best.jpg``,
        ``candidates/cand_NNN.blend`` and their ``.jpg``), once ready."""
        self.job: dict = {}
        self._thread = threading.Thread(target=self._run, name="matfarm-job", daemon=True)

    def start(self) -> JobSession:
        self._thread.start()
        return self

    @property
    def status(self) -> Status:
        with self._lock:
            return self._status

    def _set(self, **changes: object) -> None:
        with self._lock:
            self._status = replace(self._status, **changes)

    def cancel(self) -> None:
        """Ask for the job to end; the thread tells the server."""
        self._cancel.set()

    def join(self, timeout: float | None = None) -> None:
        self._thread.join(timeout)

    def cleanup(self) -> None:
        """Remove the downloaded files."""
        shutil.rmtree(self.folder, ignore_errors=True)

    def _run(self) -> None:
        try:
            job = self.client.submit(self._image, self._filename, self.spec)
            self._image = b""
            self._set(phase="running", job_id=str(job["id"]), **_progress(job))
            job = self._follow(str(job["id"]))
            self.job = job
            state = job.get("state")
            if state == "done":
                self._set(phase="downloading", **_progress(job),
                          summary=dict(job.get("summary") or {}))
                self._download(job)
                self._set(phase="ready")
            elif state == "cancelled":
                self._set(phase="cancelled", **_progress(job))
            else:
                self._set(phase="failed", **_progress(job),
                          error=f"the job failed on the server: {job.get('error') or state}")
        except ServerError as err:
            self._set(phase="failed", error=str(err))
        except (KeyError, TypeError, ValueError) as err:
            self._set(phase="failed", error=f"the server's answer was not understood: {err}")

    def _follow(self, job_id: str) -> dict:
        asked = False
        while True:
            if self._cancel.is_set() and not asked:
                self.client.cancel(job_id)
                asked = True
            job = self.client.job(job_id)
            self._set(**_progress(job))
            if job.get("state") in TERMINAL:
                return job
            if asked:
                time.sleep(self.poll_s)
            else:
                self._cancel.wait(self.poll_s)

    def wanted(self, artifacts: list[str]) -> list[str]:
        """The artifacts to download: the best material and render, and the ``top`` next
        best candidates' materials with their renders (in the server's order)."""
        names = [n for n in ("best.blend", "best.jpg", "result.json") if n in artifacts]
        blends = sorted(n for n in artifacts
                        if n.startswith("candidates/") and n.endswith(".blend"))[:self.top]
        return names + [x for b in blends for x in (b, b[:-len(".blend")] + ".jpg")
                        if x in artifacts]

    def _download(self, job: dict) -> None:
        names = self.wanted(list(job.get("artifacts") or []))
        if "best.blend" not in names:
            raise ServerError("the job finished without a best.blend to import")
        for name in names:
            path = self.folder / name.replace("/", "__")
            path.write_bytes(self.client.artifact(str(job["id"]), name))
            self.files[name] = path

# SPDX-License-Identifier: GPL-3.0-or-later
"""Descriptors of images kept on disk, so that an image a farm scores again and again (the
shipped library, ranked against every job's input) is described once per machine.

A descriptor is a function of the image, the metric and its configuration only (never of
the target), so it is keyed by the SHA-256 of the encoded image under a folder named by the
metric and a fingerprint of everything that could change its value (the configuration less
the device and batch size, torch's version, :data:`DESCRIPTOR_VERSION`). A value computed
from a stored descriptor is the same, bit for bit, as one computed from a fresh one.

Only metrics that split their work into ``describe`` and ``distance`` and name their
``descriptor_type`` (a dataclass of tensors and lists of tensors) can be stored; the others
are scored as usual. The store never fails a job: a folder it cannot write or a damaged
file is logged and the descriptor computed again.

Scorers that fill one store at once (the concurrent items of a batch on a fresh machine, each
with its own target) take turns through :meth:`DescriptorStore.filling`, an exclusive lock on
the store's folder: the first describes what is missing, the others then read it.
"""

from __future__ import annotations

import contextlib
import dataclasses
import fcntl
import hashlib
import io
import json
import logging
import os
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import torch

from matfarm.scoring.config import ScoringConfig

log = logging.getLogger(__name__)
DESCRIPTOR_VERSION = 1
"""Bump when a cacheable metric's descriptor changes without a configuration change."""
_NOT_IN_FINGERPRINT = frozenset({"device", "batch_size"})


def storable(metric: Any) -> bool:
    """Whether ``metric``'s descriptors can be stored (see the module docstring)."""
    return hasattr(metric, "distance") and dataclasses.is_dataclass(
        getattr(metric, "descriptor_type", None))


def fingerprint(metric_name: str, cfg: ScoringConfig) -> str:
    """Short hash of what a descriptor of ``metric_name`` under ``cfg`` depends on."""
    fields = {k: v for k, v in dataclasses.asdict(cfg).items() if k not in _NOT_IN_FINGERPRINT}
    blob = json.dumps([DESCRIPTOR_VERSION, metric_name, torch.__version__, fields],
                      sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def image_key(data: bytes) -> str:
    """The key of an encoded image: SHA-256 of its bytes."""
    return hashlib.sha256(data).hexdigest()


class DescriptorStore:
    """One metric's descriptors under ``root/<metric>-<fingerprint>/<image sha256>.pt``."""

    def __init__(self, root: str | Path, metric: Any, cfg: ScoringConfig) -> None:
        self.metric = metric
        self.dir = Path(root) / f"{metric.name}-{fingerprint(metric.name, cfg)}"
        self._writable = True

    def load(self, key: str, device: torch.device | str = "cpu") -> Any | None:
        """The stored descriptor for ``key``, or ``None`` (absent or unreadable)."""
        path = self.dir / f"{key}.pt"
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            return None
        except OSError as err:
            log.warning("descriptor store: cannot read %s (%s)", path, err)
            return None
        try:
            state = torch.load(io.BytesIO(data), map_location=device, weights_only=True)
            return self.metric.descriptor_type(**state)
        except Exception as err:  # noqa: BLE001 - a damaged file is recomputed, never fatal
            log.warning("descriptor store: %s is damaged (%s); describing again", path, err)
            with contextlib.suppress(OSError):
                path.unlink(missing_ok=True)
            return None

    @contextlib.contextmanager
    def filling(self) -> Iterator[None]:
        """Hold the store's lock (``flock`` on ``.filling.lock`` in its folder) while
        describing what it lacks; load again inside, since another scorer may have just
        stored it. Without a writable folder there is nothing to share and no lock."""
        try:
            self.dir.mkdir(parents=True, exist_ok=True)
            fd = os.open(self.dir / ".filling.lock", os.O_RDWR | os.O_CREAT, 0o644)
        except OSError:
            yield
            return
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
            yield
        finally:
            os.close(fd)  # releases the lock

    def save(self, key: str, descriptor: Any) -> None:
        """Store ``descriptor`` under ``key`` (atomically; errors are logged once)."""
        if not self._writable:
            return
        state = {f.name: getattr(descriptor, f.name) for f in dataclasses.fields(descriptor)}
        buf = io.BytesIO()
        torch.save(state, buf)
        path = self.dir / f"{key}.pt"
        tmp = path.with_name(f".{key}.{uuid.uuid4().hex}.tmp")
        try:
            self.dir.mkdir(parents=True, exist_ok=True)
            tmp.write_bytes(buf.getvalue())
            os.replace(tmp, path)
        except OSError as err:
            self._writable = False
            with contextlib.suppress(OSError):
                tmp.unlink(missing_ok=True)
            log.warning("descriptor store: cannot write %s (%s); not storing descriptors",
                        self.dir, err)

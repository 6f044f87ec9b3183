# SPDX-License-Identifier: GPL-3.0-or-later
"""Start an embedded local Ray, or connect to an existing cluster. The only ``ray.init``.

Resources are explicit: a local Ray advertises ``render_slots`` Blender slots (each render
worker takes one slot and ``render_threads`` CPUs), the machine's GPUs as sampler GPUs and
``scorer_slots`` scorer slots. A remote cluster advertises its own (see ``infra/``).
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass, field

from matfarm.cluster.resources import BLENDER_SLOT, SAMPLER_GPU, SCORER_SLOT
from matfarm.errors import ConfigError

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class ClusterSettings:
    """Where Ray runs and what it offers."""

    address: str | None = None
    """``ray://host:port`` or ``host:port`` of an existing cluster; ``None``: embedded local."""
    num_cpus: int | None = None
    """CPUs of the embedded Ray (``None``: all of this machine's)."""
    render_slots: int | None = None
    """Blender slots of the embedded Ray (``None``: one per CPU)."""
    sampler_gpus: int | None = None
    """GPUs of the embedded Ray (``None``: the ones Ray detects). Given explicitly, the
    embedded Ray also advertises that many ``matfarm_sampler_gpu`` slots."""
    scorer_slots: int = 1
    """Scorer slots of the embedded Ray."""
    namespace: str = "matfarm"
    worker_niceness: int = 0
    """Nice level of the embedded Ray's workers (Ray's default, 15, starves render workers
    whenever the driver or a scorer is busy)."""
    object_store_mb: int = 256
    """Object store of the embedded Ray (renders are small)."""
    env: dict[str, str] = field(default_factory=dict)
    """Environment variables for Ray workers (e.g. ``MATFARM_*`` settings)."""


@dataclass(frozen=True)
class ClusterInfo:
    """What the connected cluster offers."""

    address: str
    embedded: bool
    resources: dict[str, float]
    started: bool
    """Whether this call initialised Ray (so the caller should also disconnect)."""


def connect(settings: ClusterSettings | None = None) -> ClusterInfo:
    """Initialise Ray once per process (later calls return the running cluster's info)."""
    import ray

    settings = settings or ClusterSettings()
    started = not ray.is_initialized()
    if started:
        runtime_env = {"env_vars": dict(settings.env)} if settings.env else None
        try:
            if settings.address:
                ray.init(address=settings.address, namespace=settings.namespace,
                         runtime_env=runtime_env, log_to_driver=False)
            else:
                cpus = settings.num_cpus or os.cpu_count() or 1
                # "local": a new embedded instance even when another cluster runs on this
                # machine (Ray would otherwise join the one /tmp/ray/ray_current_cluster names)
                slots = {BLENDER_SLOT: float(settings.render_slots or cpus),
                         SCORER_SLOT: float(settings.scorer_slots)}
                if settings.sampler_gpus:
                    slots[SAMPLER_GPU] = float(settings.sampler_gpus)
                ray.init(address="local", num_cpus=cpus, num_gpus=settings.sampler_gpus,
                         resources=slots,
                         namespace=settings.namespace, include_dashboard=False,
                         log_to_driver=False, runtime_env=runtime_env,
                         object_store_memory=settings.object_store_mb * 2**20,
                         configure_logging=False,
                         # Ray runs workers at nice 15 by default; here they are the work
                         _system_config={"worker_niceness": settings.worker_niceness})
        except (ConnectionError, ValueError, RuntimeError) as err:
            where = settings.address or "an embedded local cluster"
            raise ConfigError(f"cannot start or reach Ray at {where}: {err}") from err
    ctx = ray.get_runtime_context()
    return ClusterInfo(address=ctx.gcs_address, embedded=not settings.address,
                       resources={k: float(v) for k, v in ray.cluster_resources().items()},
                       started=started)


def disconnect() -> None:
    """Shut the connection (and an embedded Ray) down."""
    import ray

    if ray.is_initialized():
        ray.shutdown()

# SPDX-License-Identifier: GPL-3.0-or-later
"""Names of the custom Ray resources matfarm schedules by."""

BLENDER_SLOT = "matfarm_blender_slot"
"""One persistent Blender render worker (it also takes ``render_threads`` CPUs)."""
SAMPLER_GPU = "matfarm_sampler_gpu"
"""A GPU a sampler replica (vLLM, transformers) may use."""
SCORER_SLOT = "matfarm_scorer_slot"
"""A scorer replica (metrics in torch, CPU or GPU)."""

def gpu_sampler_options(gpus: int, resources: dict[str, float]) -> dict:
    """Ray actor options of a sampler replica that needs ``gpus`` GPUs: on a cluster whose
    compute-GPU nodes advertise ``matfarm_sampler_gpu`` (infra/k8s) it asks for those slots
    too, so replicas never land on a graphics-GPU render node; elsewhere any GPU will do."""
    options: dict = {"num_gpus": gpus}
    if resources.get(SAMPLER_GPU, 0) > 0:
        options["resources"] = {SAMPLER_GPU: gpus}
    return options


THREADS_PER_WORKER = 4
"""Default: one Blender render worker per this many cores."""


def worker_plan(cpus: int, workers: int | None = None) -> tuple[int, int]:
    """(render workers, render threads per worker) for ``cpus`` cores: the cores shared out
    between the workers, at least one thread each.

    Each worker's Blender task pool is sized for its threads (``workers/child.py``), so W
    one-thread workers on W cores render W programs at a time (BENCHMARKS.md, "Render-pool
    scaling").
    """
    workers = workers or max(1, cpus // THREADS_PER_WORKER)
    return workers, max(1, cpus // workers)

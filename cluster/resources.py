# SPDX-License-Identifier: GPL-3.0-or-later
"""Names of the custom Ray resources matfarm schedules by."""

BLENDER_SLOT = "matfarm_blender_slot"
"""One persistent Blender render worker (it also takes ``render_threads`` CPUs)."""
SAMPLER_GPU = "matfarm_sampler_gpu"
"""A GPU a sampler replica (vLLM, transformers) may use."""
SCORER_SLOT = "matfarm_scorer_slot"
"""A scorer replica (metrics in torch, CPU or GPU)."""

# SPDX-License-Identifier: GPL-3.0-or-later
"""``matfarm run IMAGE [--n 50] [--k 20] [--mcmc-iters 200] ... --out DIR``.

One image in, the best editable material out: candidates from the sampler are rendered on a
pool of persistent Blender workers as they arrive (stop at K valid or N tried), the valid one
with the lowest loss is selected and refined by MCMC, and DIR gets ``result.json``,
``best.py``, ``best_vlmaterial.py``, ``best.jpg``, ``best.blend`` and ``candidates/``.

Runs on an embedded local Ray (or ``MATFARM_RAY_ADDRESS``) with one Blender worker per four
cores (``--workers``); ``--local`` uses Blender children of this process instead. Any image PIL
reads, of any size, is centre-cropped and resized to 512x512. The metric defaults to the
paper's style loss when VGG19 weights are present and to the weights-free ``appearance``
otherwise; the result says which one ran.
"""

from __future__ import annotations

import argparse
import asyncio
import dataclasses
import sys
from pathlib import Path
from typing import Any

from matfarm.commands.progress import Bars
from matfarm.errors import MatfarmError
from matfarm.jobs.models import MCMC_SCHEMES
from matfarm.samplers.registry import SAMPLERS


def add_parser(sub: Any, name: str) -> None:
    """Register the subcommand."""
    p = sub.add_parser(name, help="turn an image into a material (sample, select, MCMC)",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("image", type=Path, metavar="IMAGE")
    p.add_argument("--n", type=int, default=50, help="most candidates tried (N)")
    p.add_argument("--k", type=int, default=20, help="stop at this many valid (K)")
    p.add_argument("--mcmc-iters", type=int, default=200, help="MCMC rendered proposals")
    p.add_argument("--mcmc-chains", type=int, default=1, help="independent chains (C)")
    p.add_argument("--mcmc-batch", type=int, default=1,
                   help="proposals per chain per step, rendered in parallel (B)")
    p.add_argument("--p-acc", type=float, default=0.05, help="accept-anyway probability")
    p.add_argument("--mcmc-scheme", choices=MCMC_SCHEMES, default="paper",
                   help="paper: Algorithm 1 exactly (default); fast: proposals that can change"
                        " the render, screened on a cheap render (delayed acceptance)")
    p.add_argument("--sampler", default="library", choices=SAMPLERS,
                   help="library (embedded), hf (transformers), vllm (GPU), openai (endpoint)")
    p.add_argument("--model", default=None, metavar="PATH",
                   help="hf/vllm: local model folder; openai: the endpoint's model name")
    p.add_argument("--adapter", default=None, metavar="PATH",
                   help="hf: a VLMaterial checkpoint merged on load; vllm: a LoRA folder")
    p.add_argument("--openai-dialect", default=None, choices=("auto", "openai", "vllm"),
                   help="openai: the fields the endpoint takes: openai (standard only), vllm"
                        " (top_k and other vLLM/SGLang extensions), auto (ask its /models);"
                        " default MATFARM_OPENAI_DIALECT or auto")
    p.add_argument("--prompt", default="auto",
                   help="finetuned, zero-shot or gpt (auto: gpt for openai, else finetuned)")
    p.add_argument("--sampling", default="paper",
                   help="sampling preset: paper (1.0/10/0.9) or released (0.6/50/0.9)")
    p.add_argument("--temperature", type=float, default=None)
    p.add_argument("--top-k", type=int, default=None)
    p.add_argument("--top-p", type=float, default=None)
    p.add_argument("--max-tokens", type=int, default=None,
                   help="new tokens per candidate (default 2048)")
    p.add_argument("--sampler-replicas", type=int, default=None,
                   help="sampler replicas (default: MATFARM_SAMPLER_REPLICAS or 1)")
    p.add_argument("--metric", default="auto",
                   help="selection metric (auto: style with VGG19 weights, else appearance)")
    p.add_argument("--preset", default="default", help="render preset")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--workers", type=int, default=None,
                   help="render workers sharing the cores (default: one per 4 CPU cores, at "
                        "least one); MCMC uses several with --mcmc-batch/--mcmc-chains > 1")
    p.add_argument("--library-top", type=int, default=5,
                   help="library sampler: nearest materials to vary")
    p.add_argument("--library-cross", type=int, default=3, metavar="EVERY",
                   help="library sampler: every EVERY-th variant recombines two of the nearest "
                        "materials (0: none)")
    p.add_argument("--export-top", type=int, default=0, metavar="M",
                   help="also write the M next best valid candidates as "
                        "candidates/cand_NNN.blend (0..10; default 0)")
    p.add_argument("--no-colour-fit", dest="colour_fit", action="store_false",
                   help="library sampler: try the nearest materials in their own colours "
                        "(default: fitted to the photo's colours first)")
    p.add_argument("--local", action="store_true", help="no Ray: workers in this process")
    p.add_argument("--out", type=Path, default=None, metavar="DIR",
                   help="output directory (default: out/run-<image name>)")


def _mcmc_line(result: Any) -> str:
    stats = result.mcmc_stats
    if stats is None:
        return str(len(result.mcmc))
    return (f"{stats.full_renders} rendered of {stats.considered} considered ({stats.scheme}),"
            f" {stats.render_changed} changed the render, {stats.accepted} accepted")


def _summary(result: Any, out: Path) -> str:
    best = result.best
    rows = [("metric", result.metric), ("tried (n)", str(result.n)),
            ("valid (k)", str(result.k)), ("correctness k/n", f"{result.correctness:.3f}"),
            ("selected", f"candidate {result.selected}" if result.selected is not None
             else "none valid")]
    if best is not None:
        rows += [("selected loss", f"{best.selected_loss:.6g}"),
                 ("MCMC proposals", _mcmc_line(result)),
                 ("best loss", f"{best.loss:.6g} ({best.origin})"),
                 ("improvement", f"{100 * best.improvement:.1f} %")]
    rows += [(f"time: {k}", f"{v:.1f} s") for k, v in result.timings.items()
             if not k.startswith("sampling_")]
    rows.append(("results", str(out)))
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"  {k:<{width}}  {v}" for k, v in rows) + "\n"


def _farm(args: argparse.Namespace, settings: Any, jobs: int = 1) -> tuple[Any, Any]:
    """(farm, stop) for ``jobs`` jobs at once rendering with ``settings``
    (``matfarm.farm.build_farm`` with this command line's plan)."""
    from matfarm.farm import FarmPlan, build_farm
    from matfarm.settings import load_settings

    env = load_settings()
    if getattr(args, "openai_dialect", None):
        env = dataclasses.replace(env, openai_dialect=args.openai_dialect)
    return build_farm(env, FarmPlan(workers=args.workers, local=bool(args.local), jobs=jobs,
                                    render=settings,
                                    sampler_replicas=getattr(args, "sampler_replicas", None)))


def run(args: argparse.Namespace) -> int:
    """Run one job; 0 on success, 1 when no candidate was valid, 2 on bad input."""
    from matfarm.jobs.inputs import PreparedInput
    from matfarm.jobs.models import JobSpec
    from matfarm.jobs.run import run_job
    from matfarm.workers.settings import PRESETS

    out = args.out or Path("out") / f"run-{args.image.stem}"
    try:
        spec = JobSpec(n=args.n, k=args.k, mcmc_iters=args.mcmc_iters,
                       mcmc_chains=args.mcmc_chains, mcmc_batch=args.mcmc_batch,
                       p_acc=args.p_acc, mcmc_scheme=args.mcmc_scheme,
                       sampler=args.sampler, metric=args.metric,
                       preset=args.preset, seed=args.seed, library_top=args.library_top,
                       colour_fit=args.colour_fit, library_cross=args.library_cross,
                       export_top=args.export_top, model=args.model, adapter=args.adapter,
                       prompt=args.prompt,
                       sampling=args.sampling, temperature=args.temperature,
                       top_k=args.top_k, top_p=args.top_p,
                       max_tokens=args.max_tokens).check()
        image = PreparedInput.of(args.image)  # a bad image fails here, before any worker
        if args.workers is not None and args.workers < 1:
            raise MatfarmError("--workers must be at least 1")
        if args.openai_dialect and args.sampler != "openai":
            raise MatfarmError("--openai-dialect is for --sampler openai")
        if args.sampler_replicas is not None and args.sampler_replicas < 1:
            raise MatfarmError("--sampler-replicas must be at least 1")
        for path in (args.model, args.adapter):
            if path and args.sampler in ("hf", "vllm") and not Path(path).is_dir():
                raise MatfarmError(f"{path}: no such model folder")
    except MatfarmError as err:
        sys.stderr.write(f"matfarm run: {err}\n")
        return 2
    farm, stop = _farm(args, PRESETS[spec.preset])
    bars = Bars()
    try:
        result = asyncio.run(run_job(image, spec, farm, out, bars))
    except MatfarmError as err:
        bars.end()
        sys.stderr.write(f"matfarm run: {err}\n")
        return 2
    finally:
        farm.pool.close()
        if stop is not None:
            stop()
    bars.end()
    sys.stdout.write(_summary(result, out))
    return 0 if result.best is not None else 1

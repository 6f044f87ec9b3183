# SPDX-License-Identifier: GPL-3.0-or-later
"""Batch evaluation with the paper's protocol: a data set through one or more configurations.

Every image runs through the whole pipeline once per configuration (a named :class:`JobSpec`:
sampler, N/K, MCMC on or off...), on one farm, several images at once. Each run's best render
(and, for runs with MCMC, the selected candidate before MCMC, which is exactly what the same
run without MCMC returns) is scored against the input with the evaluation metrics, each under
the name of what really ran (``style``, ``swd-pyramid`` or ``swd-vgg19``, ``clip``), and a
metric that cannot run here is reported as missing, never replaced. Program correctness is the
run's k/n. A ground-truth program, when the manifest gives one, is rendered and scored the same
way: the ``oracle`` row.

Output folder: ``runs/<config>/<item>/`` (each run's ``matfarm run`` outputs), ``runs/oracle/``,
``state.jsonl`` (the ledger: an interrupted evaluation resumes without redoing a finished
run), ``metrics.csv`` (one row per run), ``report.md`` (the paper's table layout) and
``report.html`` (a gallery). See docs/eval.md.
"""

from __future__ import annotations

import asyncio
import json
import re
import shutil
import time
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import msgspec

from matfarm.errors import InputError, MatfarmError
from matfarm.jobs.batch import (
    IMAGE_SUFFIXES,
    FarmShare,
    Item,
    Ledger,
    check_batch_folder,
    collect,
    outcome_fields,
    run_items,
    safe_part,
)
from matfarm.jobs.budget import exhausted as budget_spent
from matfarm.jobs.events import Progress, quiet
from matfarm.jobs.farm import Farm
from matfarm.jobs.inputs import prepare_input
from matfarm.jobs.models import JobSpec
from matfarm.jobs.resume import KeptRenders
from matfarm.jobs.run import run_pipeline
from matfarm.workers.protocol import RenderRequest

PROTOCOLS = {"paper": (50, 20), "tight": (20, 4)}
"""N/K presets: the paper's main protocol and its tighter one."""
EVAL_METRICS = ("style", "swd", "clip")
ORACLE = "oracle"


class EvalConfig(msgspec.Struct, frozen=True, kw_only=True):
    """One row of the table: a name and the job spec its runs use."""

    name: str
    spec: JobSpec = JobSpec()


class EvalSpec(msgspec.Struct, frozen=True, kw_only=True):
    """What an evaluation runs."""

    configs: list[EvalConfig] = msgspec.field(
        default_factory=lambda: [EvalConfig(name="library")])
    metrics: list[str] = msgspec.field(default_factory=lambda: list(EVAL_METRICS))
    """Evaluation metrics (``style``, ``swd`` and ``clip``; each reported when it can run)."""
    top: int = 3
    """Top candidates per run shown in the gallery."""

    def check(self) -> EvalSpec:
        """Raise InputError for a spec that cannot run; returns self."""
        from matfarm.scoring import METRICS

        names = [c.name for c in self.configs]
        if not names:
            raise InputError("an evaluation needs at least one configuration")
        if len(set(names)) != len(names):
            raise InputError("configuration names must be unique")
        for c in self.configs:
            if not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._+-]{0,63}", c.name) or \
                    c.name == ORACLE:
                raise InputError(f"configuration name {c.name!r}: letters, digits and ._+-"
                                 f" only, at most 64, and not {ORACLE!r}")
            c.spec.check()
        for m in self.metrics:
            if m not in METRICS:
                raise InputError(f"unknown metric {m!r}; known: {', '.join(sorted(METRICS))}")
        if not 0 <= self.top <= 20:
            raise InputError("top must be 0..20")
        return self


def config_spec(base: JobSpec, text: str) -> EvalConfig:
    """``NAME`` or ``NAME:key=value,key=value`` (JobSpec fields, plus ``protocol=paper|tight``
    and ``mcmc=on|off``) over ``base``.

    Raises:
        InputError: The text names an unknown field or a value of the wrong type.
    """
    name, _, rest = text.partition(":")
    fields: dict[str, Any] = {}
    for pair in filter(None, (p.strip() for p in rest.split(","))):
        key, sep, value = pair.partition("=")
        if not sep:
            raise InputError(f"--config {text!r}: {pair!r} is not key=value")
        fields[key.strip().replace("-", "_")] = value.strip()
    return EvalConfig(name=name.strip(), spec=apply_fields(base, fields))


def apply_fields(base: JobSpec, fields: dict[str, Any]) -> JobSpec:
    """``base`` with ``fields`` (strings converted; ``protocol`` and ``mcmc`` expanded)."""
    fields = dict(fields)
    protocol = fields.pop("protocol", None)
    if protocol is not None:
        if protocol not in PROTOCOLS:
            raise InputError(f"protocol must be one of {', '.join(PROTOCOLS)}")
        fields.setdefault("n", PROTOCOLS[protocol][0])
        fields.setdefault("k", PROTOCOLS[protocol][1])
    mcmc = fields.pop("mcmc", None)
    if mcmc is not None:
        if str(mcmc) not in ("on", "off"):
            raise InputError("mcmc must be on or off")
        if mcmc == "off":
            fields["mcmc_iters"] = 0
    unknown = set(fields) - set(JobSpec.__struct_fields__)
    if unknown:
        raise InputError(f"unknown job setting(s): {', '.join(sorted(unknown))}")
    merged = {**msgspec.to_builtins(base), **fields}
    try:
        return msgspec.convert(merged, JobSpec, strict=False)
    except msgspec.ValidationError as err:
        raise InputError(f"job setting: {err}") from err


# -- the data set ------------------------------------------------------------------------------

def load_dataset(path: Path) -> list[Item]:
    """The items of a folder of images or a JSON-lines manifest (``image``, optional
    ``program`` (a path, or the program text), ``id`` and ``tags``; paths relative to the
    manifest).

    Raises:
        InputError: The data set does not exist, or a manifest line is malformed.
    """
    if path.is_dir():
        return collect([path], IMAGE_SUFFIXES)
    if not path.is_file():
        raise InputError(f"{path}: no such folder or manifest")
    seen: set[str] = set()
    items = [_manifest_item(path, where, entry, seen)
             for where, entry in manifest_entries(path.read_text(encoding="utf-8"), str(path))]
    if not items:
        raise InputError(f"{path}: the manifest lists no images")
    return items


def manifest_entries(text: str, name: str) -> Iterator[tuple[str, dict[str, Any]]]:
    """(``name:line``, entry) for every non-blank line of a manifest (the API checks uploads
    with it too).

    Raises:
        InputError: A line is not a JSON object with an ``image`` string.
    """
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        where = f"{name}:{number}"
        try:
            entry = json.loads(line)
        except json.JSONDecodeError as err:
            raise InputError(f"{where}: not JSON ({err.msg})") from err
        if not isinstance(entry, dict) or not isinstance(entry.get("image"), str):
            raise InputError(f"{where}: each line needs an \"image\" path")
        yield where, entry


def program_is_text(program: str) -> bool:
    """Whether a manifest's ``program`` is the program itself rather than a path."""
    return "\n" in program or "def shader_material" in program


def _manifest_item(path: Path, where: str, entry: dict[str, Any], seen: set[str]) -> Item:
    image = path.parent / entry["image"]
    raw_id = entry.get("id", Path(entry["image"]).with_suffix("").as_posix())
    item_id = "/".join(safe_part(p) for p in str(raw_id).split("/") if p not in ("", ".", ".."))
    if not item_id or item_id in seen:
        raise InputError(f"{where}: id {raw_id!r} is empty or used twice")
    seen.add(item_id)
    tags = entry.get("tags", [])
    if not isinstance(tags, list) or not all(isinstance(t, str) for t in tags):
        raise InputError(f"{where}: tags must be a list of strings")
    extra: dict[str, Any] = {"tags": tags, "image": entry["image"]}
    program = entry.get("program")
    if program is not None:
        if not isinstance(program, str):
            raise InputError(f"{where}: program must be a path or the program text")
        extra["program"] = _program_text(path.parent, program, where)
    return Item(item_id, image, tuple(item_id.split("/")[:-1]), extra)


def _program_text(base: Path, program: str, where: str) -> str:
    if program_is_text(program):
        return program
    file = base / program
    try:
        return file.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"{where}: ground-truth program {program}: {err}") from err


# -- running -----------------------------------------------------------------------------------

class Evaluation:
    """One evaluation over a data set into a folder (see the module docstring)."""

    def __init__(self, items: list[Item], spec: EvalSpec, farm: Farm, out: Path) -> None:
        self.items, self.spec, self.farm, self.out = items, spec.check(), farm, out
        self.share = FarmShare(farm)
        self._scorers: dict[tuple[str, str], Any] = {}
        self.unavailable: dict[str, str] = {}
        """Metrics that could not run here, with the reason."""

    def work(self) -> list[tuple[str, Any]]:
        """(ledger key, coroutine factory) for every run: configs x items, then oracles."""
        runs = [(f"{c.name}/{it.id}", _bind(self.run_config, c, it))
                for it in self.items for c in self.spec.configs]
        runs += [(f"{ORACLE}/{it.id}", _bind(self.run_oracle, it))
                 for it in self.items if "program" in it.extra]
        return runs

    async def run_config(self, config: EvalConfig, item: Item) -> dict[str, Any]:
        """Run the pipeline on one image with one configuration and score its outputs."""
        folder = self.out / "runs" / config.name / item.id
        with self.share.item(f"{config.name}/{item.id}") as farm:
            kept = KeptRenders(farm.pool, folder / ".renders")  # kept for a resume
            farm.pool = kept
            try:
                run = await run_pipeline(item.path, config.spec, farm, folder)
            except MatfarmError:
                shutil.rmtree(folder / ".renders", ignore_errors=True)
                _remove_if_empty(folder)
                raise
        shutil.rmtree(folder / ".renders", ignore_errors=True)
        result, outputs = run.result, run.outputs
        entry: dict[str, Any] = {
            "config": config.name, "id": item.id, "n": result.n, "k": result.k,
            "correctness": result.correctness, "metric": result.metric,
            "selected": result.selected, "time_s": result.timings.get("total", 0.0),
            "time_mcmc_s": result.timings.get("mcmc", 0.0),
            "renders_reused": kept.reused, "tags": item.extra.get("tags", [])}
        if result.best is None:
            return {**entry, "valid": False}
        ranked = sorted((c for c in result.candidates if c.loss is not None),
                        key=lambda c: c.loss)
        scores = await self.score(outputs.input_jpeg, [outputs.best_jpeg, outputs.selected_jpeg])
        return {**entry, "valid": True, "selected_loss": result.best.selected_loss,
                "best_loss": result.best.loss, "improvement": result.best.improvement,
                "best_origin": result.best.origin, "mcmc": len(result.mcmc),
                "top": [[c.index, c.loss] for c in ranked[:self.spec.top]],
                "scores": {m: v[0] for m, v in scores.items()},
                "scores_before_mcmc": {m: v[1] for m, v in scores.items()}}

    async def run_oracle(self, item: Item) -> dict[str, Any]:
        """Render the item's ground-truth program and score it against the input."""
        folder = self.out / "runs" / ORACLE / item.id
        folder.mkdir(parents=True, exist_ok=True)
        target = await asyncio.to_thread(prepare_input, item.path)
        (folder / "input.jpg").write_bytes(target)
        (folder / "program.py").write_text(item.extra["program"], encoding="utf-8")
        settings = self.farm.settings_for(self.spec.configs[0].spec.preset)
        t0 = time.monotonic()
        with self.share.item(f"{ORACLE}/{item.id}") as farm:
            farm.pool.submit("gt", RenderRequest(request_id=uuid.uuid4().hex,
                                                 source=item.extra["program"],
                                                 name=item.id, settings=settings))
            _, res = await farm.pool.next()
        entry: dict[str, Any] = {"config": ORACLE, "id": item.id, "n": 1, "k": int(res.valid),
                                 "correctness": float(res.valid), "valid": res.valid,
                                 "time_s": time.monotonic() - t0,
                                 "tags": item.extra.get("tags", [])}
        if not res.valid:
            return {**entry, "error": f"{res.error_kind}: {res.reason}"}
        (folder / "render.jpg").write_bytes(res.jpeg)
        scores = await self.score(target, [res.jpeg])
        return {**entry, "scores": {m: v[0] for m, v in scores.items()}}

    async def score(self, target: bytes, jpegs: list[bytes]) -> dict[str, list[float]]:
        """Each available evaluation metric's values for ``jpegs`` against ``target``,
        keyed by the name of the metric that ran."""
        return await asyncio.to_thread(self._score_now, target, jpegs)

    def _score_now(self, target: bytes, jpegs: list[bytes]) -> dict[str, list[float]]:
        from matfarm.scoring import MetricUnavailableError, Scorer, ScoringConfig
        from matfarm.scoring.images import decode_image

        cfg = self.farm.scoring() or ScoringConfig()
        images = [decode_image(data) for data in (target, *jpegs)]
        out: dict[str, list[float]] = {}
        for metric in self.spec.metrics:
            if metric in self.unavailable:
                continue
            try:
                scorer = Scorer(metric, images[0], cfg)
            except MetricUnavailableError as err:
                self.unavailable[metric] = err.reason
                continue
            out[scorer.name] = list(scorer.score(images[1:]).values)
        return out


def _remove_if_empty(folder: Path) -> None:
    try:
        folder.rmdir()
    except OSError:
        pass


def _bind(fn: Any, *args: Any) -> Any:
    return lambda: fn(*args)


async def evaluate(dataset: Path, spec: EvalSpec, farm: Farm, out: Path,
                   progress: Progress = quiet, parallel: int = 2,
                   retry_failed: bool = False) -> dict[str, Any]:
    """Run (or resume) an evaluation and write its reports; returns the summary."""
    from matfarm.jobs.eval_report import write_reports

    spec.check()
    items = load_dataset(dataset)
    check_batch_folder(out, "eval", {"dataset": str(dataset), **msgspec.to_builtins(spec)})
    ledger = Ledger(out)
    ev = Evaluation(items, spec, farm, out)
    t0 = time.monotonic()
    outcome = await run_items(ev.work(), ledger, parallel, progress, retry_failed, "eval",
                              spent=lambda: budget_spent(farm.pool))
    summary = {"items": len(items), "runs": outcome.total, **outcome_fields(outcome),
               "wall_s": time.monotonic() - t0, "workers": farm.pool.size,
               "parallel": parallel, "unavailable_metrics": ev.unavailable}
    write_reports(out, spec, items, ledger, summary, farm.scoring())
    return summary

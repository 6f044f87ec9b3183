# SPDX-License-Identifier: GPL-3.0-or-later
"""Data-set augmentation: parameter-space variations of material programs, packaged for
fine-tuning (REFERENCE 8.3-8.4).

Per material (one per input program): the original is rendered once on the pool with
``describe`` (an invalid original fails the material); its graph, in Blender 3.3 terms, is the
base of every trial. Trial ``i`` perturbs the base with the augmentation mode (+-25 %, random
hue, defaults drawn with probability 0.2) from a generator seeded with ``(seed, material key,
i)``, where the key is a SHA-256 of the material id, and resets parameters to their defaults
until the full chat fits the token budget (else the trial is rejected as ``tokens``). Trials
render in parallel (a window of the pool's size), but are judged strictly in trial order:

- ``invalid:<error_kind>``: the render is not valid (the 12,000-byte rule and friends);
- ``small``: the JPEG is under ``max(12000, min_size_ratio * size of the original's JPEG)``;
- ``duplicate``: more than ``duplicate_fraction`` of its pixels are within
  ``duplicate_tolerance`` on every channel of an earlier accepted variation;

until ``variants`` are accepted or ``max_trials`` are judged, or early: after ``early_trials``
judged trials with fewer than ``variants**2 / max_trials`` accepted. Trials still rendering then
are cancelled, so the outcome is the same with one worker or many.

Outputs (``DIR``): ``data/<material>/orig.py`` + ``orig.jpg`` (the original in the
``vlmaterial`` dialect) and ``var_00000.py`` + ``.jpg``... (accepted variations, in acceptance
order), each material written to ``.partial/`` and moved into place when complete;
``state.jsonl`` (the batch ledger: resume redoes no finished material); ``train.jsonl``,
``val.jsonl``, ``test.jsonl`` and ``manifest.jsonl`` in the paper's conversation format, split
by material; ``summary.json``. See docs/augment.md.
"""

from __future__ import annotations

import hashlib
import io
import json
import math
import os
import shutil
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import msgspec
import numpy as np

from matfarm.errors import InputError
from matfarm.jobs.batch import (
    PROGRAM_SUFFIXES,
    FarmShare,
    Item,
    Ledger,
    check_batch_folder,
    collect,
    run_items,
    write_json,
)
from matfarm.jobs.budget import exhausted as budget_spent
from matfarm.jobs.events import Progress, quiet
from matfarm.materials.downgrade import to_33
from matfarm.materials.graph import MaterialGraph
from matfarm.materials.mutate import AUG, MutationError, mutate
from matfarm.materials.tokens import EstimatedCounter, TokenCounter, token_counter
from matfarm.materials.transpile import write_program
from matfarm.samplers.prompts import FINETUNED
from matfarm.workers.protocol import RenderRequest, RenderResult
from matfarm.workers.settings import PRESETS, RenderSettings

if TYPE_CHECKING:
    from matfarm.jobs.farm import Farm

SPLITS = ("train", "val", "test")
HUMAN = "<image>\n" + FINETUNED
"""The human turn of every conversation (the fine-tuned prompt after the image)."""
DATA = "data"
PARTIAL = ".partial"
REJECT_REASONS = ("tokens", "small", "duplicate")
"""Rejection reasons besides ``invalid:<error_kind>``."""


class AugmentSpec(msgspec.Struct, frozen=True, kw_only=True):
    """What an augmentation batch does (the paper's defaults)."""

    variants: int = 10
    """Variations to accept per material (the paper's ``num_samples``)."""
    max_trials: int = 50
    """Trials per material at most (``max_samples``)."""
    early_trials: int = 20
    """After this many trials, give up on a material with fewer than
    ``variants**2 / max_trials`` accepted."""
    seed: int = 0
    """Seed of the trial generators."""
    min_size_ratio: float = 0.4
    """A variation's JPEG must be at least this fraction of the original's (and 12,000 B)."""
    min_bytes: int = 12000
    """Smallest JPEG a variation may have, in bytes."""
    duplicate_fraction: float = 0.9
    """A variation is a duplicate when more than this fraction of pixels match..."""
    duplicate_tolerance: float = 0.05
    """...within this much on every channel (pixel values in [0, 1])."""
    token_budget: int = 2048
    """Longest conversation (human + assistant turn), in tokens."""
    split: tuple[float, float, float] = (0.9, 0.05, 0.05)
    """Train, validation and test fractions of the materials."""
    split_seed: int = 42
    """Seed of the split."""
    preset: str = "default"
    """Render preset (``matfarm.workers.settings.PRESETS``)."""

    def check(self) -> AugmentSpec:
        """``self`` if every value is usable.

        Raises:
            InputError: A value is out of range (the message names it).
        """
        problems = []
        if self.variants < 1:
            problems.append("variants must be at least 1")
        if self.max_trials < self.variants:
            problems.append("max_trials must be at least variants")
        if self.early_trials < 1:
            problems.append("early_trials must be at least 1")
        if not 0.0 <= self.min_size_ratio <= 1.0:
            problems.append("min_size_ratio must be in [0, 1]")
        if not 0.0 < self.duplicate_fraction <= 1.0 or not 0.0 <= self.duplicate_tolerance < 1:
            problems.append("duplicate_fraction must be in (0, 1], duplicate_tolerance in [0, 1)")
        if self.token_budget < 1:
            problems.append("token_budget must be at least 1")
        if any(r < 0 for r in self.split) or not math.isclose(sum(self.split), 1.0):
            problems.append("split fractions must be non-negative and sum to 1")
        if self.preset not in PRESETS:
            problems.append(f"unknown preset {self.preset!r} (known: {', '.join(PRESETS)})")
        if problems:
            raise InputError("; ".join(problems))
        return self

    @property
    def min_accepted(self) -> float:
        """Accepted variations needed after ``early_trials`` to go on."""
        return self.variants ** 2 / self.max_trials

    def to_dict(self) -> dict[str, Any]:
        """Plain-JSON form (the batch folder's recorded settings; lists, not tuples)."""
        return json.loads(msgspec.json.encode(self))


def conversation(code: str) -> list[dict[str, str]]:
    """The training conversation for ``code`` (the paper's ``conversations`` field)."""
    return [{"from": "human", "value": HUMAN},
            {"from": "gpt", "value": "```python\n" + code + "```"}]


def chat_tokens(counter: TokenCounter, code: str) -> int:
    """Tokens of the whole conversation for ``code``: both turns' text (no chat-template
    special tokens)."""
    return sum(counter.count(turn["value"]) for turn in conversation(code))


def material_key(material: str) -> int:
    """A stable 64-bit number for a material id (SHA-256; Python's ``hash`` is salted)."""
    return int.from_bytes(hashlib.sha256(material.encode("utf-8")).digest()[:8], "big")


def trial_rng(spec: AugmentSpec, material: str, trial: int) -> np.random.Generator:
    """The generator of one trial: seeded with (seed, material key, trial index)."""
    return np.random.default_rng([spec.seed, material_key(material), trial])


def program_text(graph: MaterialGraph) -> str:
    """A Blender 3.3-level graph as a ``vlmaterial`` program."""
    return write_program(graph, "vlmaterial", graph)[0]


def node_types(graph: MaterialGraph) -> list[str]:
    """The node types the output reaches (what the program holds)."""
    out = graph.output_node()
    if out is None:
        return sorted({n.type for n in graph.nodes})
    seen, stack = set(), [out.name]
    while stack:
        name = stack.pop()
        if name not in seen:
            seen.add(name)
            stack += [lk.from_node for lk in graph.links_into(name)]
    return sorted({graph.node(n).type for n in seen})


def pixels(jpeg: bytes) -> np.ndarray:
    """A JPEG as an HxWx3 float array in [0, 1]."""
    from PIL import Image

    with Image.open(io.BytesIO(jpeg)) as img:
        return np.asarray(img.convert("RGB"), dtype=np.float32) / 255.0


def is_duplicate(a: np.ndarray, b: np.ndarray, spec: AugmentSpec) -> bool:
    """Whether more than ``duplicate_fraction`` of the pixels of ``a`` and ``b`` are within
    ``duplicate_tolerance`` on every channel (images of different sizes never are)."""
    if a.shape != b.shape:
        return False
    close = np.all(np.abs(a - b) <= spec.duplicate_tolerance, axis=-1)
    return float(close.mean()) > spec.duplicate_fraction


class MaterialFailed(InputError):
    """A material could not be augmented at all (its original is unusable)."""


@dataclass
class Accepted:
    """One accepted variation."""

    trial: int
    source: str
    jpeg: bytes
    tokens: int
    image: np.ndarray


@dataclass
class Trials:
    """The in-order judgement of one material's trials (no rendering here)."""

    spec: AugmentSpec
    orig_bytes: int
    judged: int = 0
    accepted: list[Accepted] = field(default_factory=list)
    rejected: dict[str, int] = field(default_factory=dict)
    aborted_early: bool = False

    @property
    def min_jpeg(self) -> int:
        """Smallest JPEG a variation may have."""
        return max(self.spec.min_bytes, math.ceil(self.spec.min_size_ratio * self.orig_bytes))

    @property
    def finished(self) -> bool:
        """Whether no further trial is judged."""
        return (self.aborted_early or len(self.accepted) >= self.spec.variants
                or self.judged >= self.spec.max_trials)

    def judge(self, trial: int, source: str, tokens: int, res: RenderResult | None) -> str:
        """Judge the next trial (``res`` None: it did not fit the token budget); returns
        ``accepted`` or the rejection reason."""
        if trial != self.judged or self.finished:
            raise ValueError(f"trial {trial} judged out of order (next: {self.judged})")
        verdict, image = self._verdict(res)
        if res is not None and image is not None:
            self.accepted.append(Accepted(trial, source, res.jpeg, tokens, image))
        else:
            self.rejected[verdict] = self.rejected.get(verdict, 0) + 1
        self.judged += 1
        if (self.judged == self.spec.early_trials and not self.finished
                and len(self.accepted) < self.spec.min_accepted):
            self.aborted_early = True
        return verdict

    def _verdict(self, res: RenderResult | None) -> tuple[str, np.ndarray | None]:
        if res is None:
            return "tokens", None
        if not res.valid:
            return f"invalid:{res.error_kind}", None
        if len(res.jpeg) < self.min_jpeg:
            return "small", None
        image = pixels(res.jpeg)
        if any(is_duplicate(image, a.image, self.spec) for a in self.accepted):
            return "duplicate", None
        return "accepted", image

    def stats(self) -> dict[str, Any]:
        """What the ledger and summary keep about the trials."""
        return {"trials": self.judged, "accepted": len(self.accepted),
                "rejected": dict(sorted(self.rejected.items())),
                "aborted_early": self.aborted_early, "min_jpeg_bytes": self.min_jpeg}


@dataclass
class Original:
    """A material's original, ready to vary."""

    graph: MaterialGraph
    """The base graph, in Blender 3.3 terms."""
    source: str
    """Its ``vlmaterial`` program."""
    jpeg: bytes
    tokens: int
    approximations: list[str]


@dataclass
class _Context:
    spec: AugmentSpec
    settings: RenderSettings
    counter: TokenCounter
    out: Path


def _request(source: str, name: str, settings: RenderSettings, **kw: Any) -> RenderRequest:
    return RenderRequest(request_id=uuid.uuid4().hex, source=source, name=name,
                         settings=settings, **kw)


async def _render(pool: Any, tag: Any, req: RenderRequest) -> RenderResult:
    pool.submit(tag, req)
    got, res = await pool.next()
    assert got == tag, f"unexpected result {got!r}"
    return res


def _line(res: RenderResult) -> str:
    """A result's reason on one line."""
    return " ".join(res.reason.split())


async def _original(item: Item, ctx: _Context, pool: Any) -> Original:
    """Render and describe the original; its base graph and ``vlmaterial`` program."""
    try:
        source = item.path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise MaterialFailed(f"{item.path}: {err}") from err
    res = await _render(pool, ("orig", 0), _request(source, item.id, ctx.settings,
                                                    describe=True))
    if not res.valid or res.graph is None:
        raise MaterialFailed(f"the original is not valid ({res.error_kind}: {_line(res)})")
    down = to_33(res.program_graph or res.graph.without_reroutes())
    text = program_text(down.graph)
    jpeg = res.jpeg
    if down.approximations:  # the 3.3 program is not the original: render what we keep
        res = await _render(pool, ("orig", 1), _request(text, item.id, ctx.settings,
                                                        dialect="3.3"))
        if not res.valid:
            raise MaterialFailed("the original in the vlmaterial dialect is not valid"
                                 f" ({res.error_kind}: {_line(res)})")
        jpeg = res.jpeg
    return Original(down.graph, text, jpeg, chat_tokens(ctx.counter, text),
                    list(down.approximations))


def _make_trial(item: Item, ctx: _Context, orig: Original, i: int) -> tuple[str, int] | None:
    """Trial ``i``'s program and token count, or None when it cannot fit the budget."""
    budget = ctx.spec.token_budget

    def fits(g: MaterialGraph) -> bool:
        return chat_tokens(ctx.counter, program_text(g)) <= budget

    try:
        m = mutate(orig.graph, trial_rng(ctx.spec, item.id, i), AUG, fits=fits)
    except MutationError:
        return None
    source = program_text(m.graph)
    return source, chat_tokens(ctx.counter, source)


async def _run_trials(item: Item, ctx: _Context, orig: Original, pool: Any) -> Trials:
    """Render trials in a window of the pool's size; judge them in trial order."""
    trials = Trials(ctx.spec, len(orig.jpeg))
    made: dict[int, tuple[str, int] | None] = {}
    done: dict[int, RenderResult] = {}
    running: set[int] = set()
    window = max(1, pool.size)
    submitted = 0
    try:
        while not trials.finished:
            while (submitted < ctx.spec.max_trials and len(running) < window
                   and submitted - trials.judged < 4 * window):
                made[submitted] = trial = _make_trial(item, ctx, orig, submitted)
                if trial is not None:
                    pool.submit(("trial", submitted), _request(
                        trial[0], f"{item.id}#{submitted}", ctx.settings, dialect="3.3"))
                    running.add(submitted)
                submitted += 1
            i = trials.judged
            if made[i] is not None and i not in done:
                (_, tag), res = await pool.next()
                running.discard(tag)
                done[tag] = res
                continue
            trial = made.pop(i)
            if trial is None:
                trials.judge(i, "", 0, None)
            else:
                trials.judge(i, trial[0], trial[1], done.pop(i))
    finally:
        if running:
            pool.cancel([("trial", i) for i in running])
    return trials


async def augment_material(item: Item, ctx: _Context, pool: Any) -> dict[str, Any]:
    """Augment one material and write its folder; what the ledger keeps about it."""
    orig = await _original(item, ctx, pool)
    if orig.tokens > ctx.spec.token_budget:  # the paper filters such originals out (8.1)
        raise MaterialFailed(f"the original's conversation has {orig.tokens} tokens"
                             f" ({ctx.counter.name}), over the {ctx.spec.token_budget} budget")
    trials = await _run_trials(item, ctx, orig, pool)
    files = _write_material(ctx.out, item.id, orig, trials.accepted)
    tokens = {"orig": orig.tokens}
    tokens.update({f"var_{k:05d}": a.tokens for k, a in enumerate(trials.accepted)})
    return {"source": str(item.path), "variants": len(trials.accepted), **trials.stats(),
            "accepted_trials": [a.trial for a in trials.accepted], "files": files,
            "tokens": tokens, "node_types": node_types(orig.graph),
            "orig_jpeg_bytes": len(orig.jpeg), "approximations": orig.approximations}


def _write_material(out: Path, material: str, orig: Original,
                    accepted: list[Accepted]) -> list[str]:
    """Write the material's files to ``.partial/`` and move them into ``data/``."""
    tmp = out / PARTIAL / material.replace("/", "~")  # flat: ids may nest ("a", "a/b")
    if tmp.exists():
        shutil.rmtree(tmp)
    tmp.mkdir(parents=True)
    stems = ["orig"] + [f"var_{k:05d}" for k in range(len(accepted))]
    for stem, (source, jpeg) in zip(stems, [(orig.source, orig.jpeg)] +
                                    [(a.source, a.jpeg) for a in accepted], strict=True):
        (tmp / f"{stem}.py").write_text(source, encoding="utf-8")
        (tmp / f"{stem}.jpg").write_bytes(jpeg)
    target = out / DATA / material
    target.parent.mkdir(parents=True, exist_ok=True)
    if target.exists():  # left by a run that stopped before its ledger line (or a parent id)
        for path in target.iterdir():
            if path.is_file() and (path.name.startswith(("orig.", "var_"))):
                path.unlink()
        for path in sorted(tmp.iterdir()):
            os.replace(path, target / path.name)
        tmp.rmdir()
    else:
        os.replace(tmp, target)
    return stems


def split_materials(types: dict[str, list[str]], spec: AugmentSpec) -> dict[str, str]:
    """Material -> split: a seeded shuffle cut by ``spec.split``, then every node type that
    occurs is made to occur in train (materials moved there, smallest id first)."""
    ids = sorted(types)
    n = len(ids)
    order = [ids[int(i)] for i in np.random.default_rng(spec.split_seed).permutation(n)]
    n_test = math.floor(n * spec.split[2] + 0.5)
    n_val = math.floor(n * spec.split[1] + 0.5)
    if n and n_test + n_val >= n:  # keep at least one training material
        n_val = max(0, n - 1 - n_test)
        n_test = min(n_test, n - 1)
    split = {m: "test" for m in order[:n_test]}
    split.update({m: "val" for m in order[n_test:n_test + n_val]})
    split.update({m: "train" for m in order[n_test + n_val:]})
    in_train = {t for m in ids if split[m] == "train" for t in types[m]}
    for t in sorted({t for m in ids for t in types[m]}):
        if t not in in_train:
            move = next(m for m in ids if t in types[m])
            split[move] = "train"
            in_train.update(types[move])
    return split


def package(out: Path, entries: dict[str, dict[str, Any]], spec: AugmentSpec
            ) -> dict[str, int]:
    """Write ``manifest.jsonl`` and the split files for the done materials' ``entries``;
    lines per split."""
    split = split_materials({m: e["node_types"] for m, e in entries.items()}, spec)
    lines: dict[str, list[str]] = {s: [] for s in SPLITS}
    for material in sorted(entries):
        entry = entries[material]
        for stem in entry["files"]:
            folder = out / DATA / material
            code = (folder / f"{stem}.py").read_text(encoding="utf-8")
            record = {"id": f"{material}/{stem}", "image": f"{DATA}/{material}/{stem}.jpg",
                      "conversations": conversation(code), "material": material,
                      "split": split[material], "tokens": entry["tokens"][stem],
                      "kind": "original" if stem == "orig" else "variation"}
            lines[split[material]].append(json.dumps(record, sort_keys=True) + "\n")
    _write_lines(out / "manifest.jsonl", [x for s in SPLITS for x in lines[s]])
    for s in SPLITS:
        _write_lines(out / f"{s}.jsonl", lines[s])
    return {s: len(lines[s]) for s in SPLITS}


def _write_lines(path: Path, lines: list[str]) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text("".join(lines), encoding="utf-8")
    os.replace(tmp, path)


def _summary(items: list[Item], ledger: Ledger, spec: AugmentSpec, counter: TokenCounter,
             lines: dict[str, int], resumed: int) -> dict[str, Any]:
    done = {i.id: ledger.entries[i.id] for i in items
            if ledger.entries.get(i.id, {}).get("state") == "done"}
    failed = {i.id: ledger.entries[i.id]["error"] for i in items
              if ledger.entries.get(i.id, {}).get("state") == "failed"}
    rejected: dict[str, int] = {}
    for e in done.values():
        for k, v in e["rejected"].items():
            rejected[k] = rejected.get(k, 0) + v
    strip = {"item", "state", "files"}
    return {"materials": len(items), "total": len(items), "done": len(done),
            "failed": len(failed), "resumed": resumed, "originals": len(done),
            "variations": sum(e["variants"] for e in done.values()),
            "trials": sum(e["trials"] for e in done.values()),
            "aborted_early": sum(1 for e in done.values() if e["aborted_early"]),
            "rejected": dict(sorted(rejected.items())), "lines": lines,
            "token_counter": counter.name,
            "token_counter_exact": not isinstance(counter, EstimatedCounter),
            "spec": spec.to_dict(), "failures": failed,
            "per_material": {m: {k: v for k, v in e.items() if k not in strip}
                             for m, e in sorted(done.items())}}


async def augment(inputs: list[Path], spec: AugmentSpec, farm: Farm, out: Path,
                  progress: Progress = quiet, retry_failed: bool = False,
                  parallel: int | None = None,
                  counter: TokenCounter | None = None) -> dict[str, Any]:
    """Augment every material program under ``inputs`` into ``out`` (see the module
    docstring); returns the summary (also ``out/summary.json``).

    ``parallel`` materials run at once (default: twice the pool's workers). ``counter``
    defaults to the farm's configured tokenizer, else the estimate.

    Raises:
        InputError: Bad settings, no programs, or ``out`` holds another batch.
    """
    spec.check()
    items = collect(inputs, PROGRAM_SUFFIXES)
    counter = counter or token_counter(farm.process_settings().tokenizer)
    check_batch_folder(out, "augment", {**spec.to_dict(), "token_counter": counter.name})
    ledger = Ledger(out)
    ctx = _Context(spec, farm.settings_for(spec.preset), counter, out)
    share = FarmShare(farm)

    def work(item: Item) -> Callable[[], Any]:
        async def one() -> dict[str, Any]:
            with share.item(item.id) as item_farm:
                return await augment_material(item, ctx, item_farm.pool)
        return one

    outcome = await run_items([(i.id, work(i)) for i in items], ledger,
                              parallel or 2 * max(1, farm.pool.size), progress,
                              retry_failed, kind="augment",
                              spent=lambda: budget_spent(farm.pool))
    done = {i.id: ledger.entries[i.id] for i in items
            if ledger.entries.get(i.id, {}).get("state") == "done"}
    lines = package(out, done, spec)
    summary = _summary(items, ledger, spec, counter, lines, outcome.resumed)
    if outcome.skipped:
        summary["skipped"] = outcome.skipped
    write_json(out / "summary.json", summary)
    shutil.rmtree(out / PARTIAL, ignore_errors=True)
    return summary

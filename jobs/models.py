# SPDX-License-Identifier: GPL-3.0-or-later
"""Job spec and the ``result.json`` schema (``RESULT_SCHEMA_VERSION``; docs/result-schema.md)."""

from __future__ import annotations

import msgspec

from matfarm.errors import InputError
from matfarm.samplers.generation import gen_params
from matfarm.samplers.registry import ModelChoice

RESULT_SCHEMA_VERSION = 1
SPEC_SCHEMA_VERSION = 1
MCMC_SCHEMES = ("fast", "paper")


class JobSpec(msgspec.Struct, frozen=True, kw_only=True):
    """Everything that decides a job's result (timings aside)."""

    schema_version: int = SPEC_SCHEMA_VERSION
    n: int = 50
    """Most candidates tried (the paper's N)."""
    k: int = 20
    """Stop after this many valid candidates (the paper's K)."""
    mcmc_iters: int = 200
    """MCMC budget in full-quality renders of proposals (0: no refinement), in both
    schemes."""
    mcmc_scheme: str = "paper"
    """``paper``: Algorithm 1 with the paper's proposals exactly; ``fast``: proposals that can
    change the render, screened on a cheap render before a full one (delayed acceptance,
    ``jobs.mcmc``). ``paper`` stays the default until ``fast`` matches its final loss on the
    shared photos (BENCHMARKS.md, "MCMC schemes")."""
    mcmc_chains: int = 1
    """Independent chains (C)."""
    mcmc_batch: int = 1
    """Proposals per chain per step, rendered in parallel; the best goes to the test (B)."""
    p_acc: float = 0.05
    """Probability of accepting a proposal that is not better."""
    sampler: str = "library"
    """``library`` (embedded), ``hf``, ``vllm`` or ``openai``."""
    model: str | None = None
    """Model samplers: the model folder (hf, vllm) or the endpoint's model name (openai)."""
    adapter: str | None = None
    """A VLMaterial checkpoint (hf) or a LoRA folder (vllm) applied to ``model``."""
    prompt: str = "auto"
    """``finetuned``, ``zero-shot``, ``gpt``; ``auto``: ``gpt`` for openai, else
    ``finetuned``."""
    sampling: str = "paper"
    """Sampling preset (``paper``: 1.0 / 10 / 0.9; ``released``: 0.6 / 50 / 0.9)."""
    temperature: float | None = None
    top_k: int | None = None
    top_p: float | None = None
    max_tokens: int | None = None
    """New tokens per candidate (``None``: the preset's 2,048)."""
    metric: str = "auto"
    """Selection metric; ``auto``: ``style`` when VGG19 weights are present, else
    ``appearance`` (the chosen name is recorded in the result)."""
    preset: str = "default"
    """Render preset (``workers.settings.PRESETS``)."""
    seed: int = 0
    library_top: int = 5
    """Library sampler: how many nearest materials to vary."""
    colour_fit: bool = True
    """Library sampler: fit those materials' colours to the input before they are tried
    (``jobs.colour_fit``; a few 128 px renders per material)."""
    library_cross: int = 3
    """Library sampler: every this-many-th variant recombines two of the nearest materials
    (``materials.crossover``; 0: augmentation variants only)."""
    export_top: int = 0
    """Also export the next best valid candidates after the selected one (lowest loss
    first), up to this many, as ``candidates/cand_NNN.blend`` (the Blender extension
    imports them as alternatives)."""

    def check(self) -> JobSpec:
        """Raise InputError for values out of bounds; returns self."""
        from matfarm.workers.settings import PRESETS

        rules = [(1 <= self.n <= 10000, "n must be 1..10000"),
                 (1 <= self.k <= self.n, "k must be 1..n"),
                 (0 <= self.mcmc_iters <= 100000, "mcmc_iters must be 0..100000"),
                 (1 <= self.mcmc_chains <= 64, "mcmc_chains must be 1..64"),
                 (1 <= self.mcmc_batch <= 64, "mcmc_batch must be 1..64"),
                 (0.0 <= self.p_acc <= 1.0, "p_acc must be in [0, 1]"),
                 (self.mcmc_scheme in MCMC_SCHEMES,
                  f"mcmc_scheme must be one of {list(MCMC_SCHEMES)}"),
                 (self.preset in PRESETS, f"preset must be one of {sorted(PRESETS)}"),
                 (1 <= self.library_top <= 100, "library_top must be 1..100"),
                 (0 <= self.library_cross <= 100, "library_cross must be 0..100"),
                 (0 <= self.export_top <= 10, "export_top must be 0..10")]
        for ok, message in rules:
            if not ok:
                raise InputError(message)
        if self.sampler != "library":
            self.model_choice()
        return self

    def model_choice(self) -> ModelChoice:
        """The model sampler this spec asks for (InputError when it is unusable)."""
        return ModelChoice(sampler=self.sampler, model=self.model, adapter=self.adapter,
                           prompt=self.prompt,
                           params=gen_params(self.sampling, self.temperature, self.top_k,
                                             self.top_p, self.max_tokens)).check()


class CandidateRecord(msgspec.Struct, frozen=True, kw_only=True):
    """One tried candidate (sample order)."""

    index: int
    origin: str
    valid: bool
    error_kind: str | None = None
    reason: str = ""
    jpeg_bytes: int = 0
    loss: float | None = None
    """Selection-metric loss (valid candidates only)."""
    exec_s: float = 0.0
    render_s: float = 0.0


class Proposal(msgspec.Struct, frozen=True, kw_only=True):
    """One MCMC proposal rendered at full quality."""

    index: int
    """Position: ((step * chains) + chain) * batch + slot (``fast``: among the proposals
    considered, screened ones included)."""
    chain: int
    step: int
    slot: int
    valid: bool
    loss: float | None
    changed: list[str]
    """Parameter ids the proposal changed."""
    chosen: bool
    """Best of its chain's batch (the one that went to the acceptance test)."""
    accepted: bool
    current_loss: float
    """The chain's loss after this step's test."""
    render_s: float = 0.0
    render_changed: bool | None = None
    """Whether the render differs from the chain's current render (``None``: not known)."""
    cheap_loss: float | None = None
    """``fast``: the loss of its cheap render (the screen it passed)."""


class Screened(msgspec.Struct, frozen=True, kw_only=True):
    """A ``fast``-scheme proposal that never got a full render."""

    index: int
    chain: int
    step: int
    slot: int
    reason: str
    """``invalid`` (the program failed), ``unchanged`` (the cheap render is the current
    one's), ``worse`` (its cheap loss is not below the current one's) or ``budget`` (it
    passed, but the full renders were used up)."""
    cheap_loss: float | None = None
    changed: list[str] = []


class McmcStats(msgspec.Struct, frozen=True, kw_only=True):
    """What the MCMC stage spent (``result.json``'s ``mcmc_stats``; its wall time is
    ``timings.mcmc``)."""

    scheme: str
    considered: int
    """Proposals drawn."""
    full_renders: int
    """Proposals rendered at full quality (at most ``mcmc_iters``)."""
    cheap_renders: int
    """Cheap renders (``fast``: every proposal, plus the start)."""
    render_changed: int
    """Full renders that differ from their chain's current render."""
    accepted: int


class Best(msgspec.Struct, frozen=True, kw_only=True):
    """The material the job returns."""

    loss: float
    origin: str
    """``candidate:<i>`` or ``mcmc:<proposal index>``."""
    selected_loss: float
    """Loss of the selected candidate before MCMC."""
    improvement: float
    """1 - loss / selected_loss (0 when MCMC found nothing better)."""
    vlmaterial_approximations: list[str] = []


class FitRecord(msgspec.Struct, frozen=True, kw_only=True):
    """What one colour fit did (``result.json``'s ``colour_fits``; ``jobs.colour_fit``)."""

    key: str
    params: list[str]
    """The colour parameters moved (empty: the material has none, it was kept)."""
    shift: list[float]
    """The chosen ``(log_gain_r, log_gain_g, log_gain_b, log_contrast)``."""
    renders: int
    lab_distance_before: float | None
    """Mean CIELAB distance, photo to the material as it was."""
    lab_distance_after: float | None
    """The same for the material the fit chose."""
    spread_before: float | None
    """The render's L* spread as it was (the photo's: ``target_spread``)."""
    spread_after: float | None
    target_spread: float


class JobResult(msgspec.Struct, frozen=True, kw_only=True):
    """``result.json``."""

    schema_version: int = RESULT_SCHEMA_VERSION
    input: str
    spec: JobSpec
    metric: str
    render_settings: dict
    n: int
    """Candidates counted: index of the K-th valid one + 1, or the number tried."""
    k: int
    """Valid candidates among those n."""
    correctness: float
    """k / n."""
    candidates: list[CandidateRecord]
    selected: int | None
    """Index of the selected candidate (lowest loss), None when none was valid."""
    mcmc: list[Proposal]
    """The proposals rendered at full quality."""
    best: Best | None
    timings: dict[str, float]
    """Seconds per stage (``library_index``, ``colour_fit``, ``sampling``, ``mcmc``,
    ``export``, ``total``)."""
    workers: int
    matfarm_version: str
    colour_fits: list[FitRecord] = []
    """Library sampler: what the colour fit did to each material tried as a candidate."""
    stopped: str | None = None
    """Why the job stopped short of its N/K/MCMC budget: ``render_budget`` (the service's
    per-job render-time budget was used up, ``jobs.budget``); ``None``: it did not."""
    render_budget_s: float | None = None
    """The per-job render-time budget it ran under (worker seconds; ``None``: none)."""
    render_used_s: float | None = None
    """Worker seconds its renders took, counted against that budget."""
    mcmc_screened: list[Screened] = []
    """``fast`` scheme: the proposals screened out on their cheap render."""
    mcmc_stats: McmcStats | None = None
    """Counts of the MCMC stage (``None``: no MCMC)."""
